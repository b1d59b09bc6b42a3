// Writes the thesis's data set exactly as Cloud::Save lays it out. Numbers are printed with
// std::to_chars in their shortest round-trip form, so a float read back is the float written (the
// thesis's ostream kept 6 digits and lost the rest) and an integral float prints as "128" as
// ostream prints it.
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "landsite/core/Error.h"
#include "landsite/io/AtomicFile.h"
#include "landsite/io/OutputSet.h"
#include "landsite/io/DataSet.h"

namespace landsite {
namespace {

constexpr int kMaxImageSide = 1 << 15;
// "-1.17549435e-38" is the longest shortest-form float, "-2147483648" the longest int32.
constexpr std::size_t kMaxPointLineBytes = 1 + 6 * 15 + 3 * 11 + 8 + 1;

// Refuses what the reader would refuse, so that every file written can be read back.
void checkWritable(const Scene& scene, const std::string& name) {
    const Image& image = scene.image;
    const std::string prefix = name + ": cannot write the data set: ";
    if (image.width <= 0 || image.height <= 0) {
        throw InputError(prefix + "the image is empty (" + std::to_string(image.width) + " x " +
                         std::to_string(image.height) + ")");
    }
    if (image.width > kMaxImageSide || image.height > kMaxImageSide) {
        throw InputError(prefix + "the image is larger than " + std::to_string(kMaxImageSide) +
                         " pixels per side");
    }
    if (image.maxval < 1 || image.maxval > 65535) {
        throw InputError(prefix + "maxval " + std::to_string(image.maxval) +
                         " is outside 1..65535");
    }
    const std::size_t samples = static_cast<std::size_t>(image.width) * image.height * 3;
    if (image.rgb.size() != samples) {
        throw InputError(prefix + "the image has " + std::to_string(image.rgb.size()) +
                         " samples, a " + std::to_string(image.width) + " x " +
                         std::to_string(image.height) + " RGB image has " +
                         std::to_string(samples));
    }
    for (std::size_t k = 0; k < samples; ++k) {
        if (image.rgb[k] > image.maxval) {
            throw InputError(prefix + "image sample " + std::to_string(k) + " is " +
                             std::to_string(image.rgb[k]) + ", larger than maxval " +
                             std::to_string(image.maxval));
        }
    }
    for (std::size_t k = 0; k < scene.points.size(); ++k) {
        const Point& p = scene.points[k];
        for (const float value : {p.x, p.y, p.z, p.r, p.g, p.b}) {
            if (!std::isfinite(value)) {
                throw InputError(prefix + "point " + std::to_string(k) +
                                 " has a value that is not finite (NaN or infinite)");
            }
        }
        if (p.i < 0 || p.i >= image.height || p.j < 0 || p.j >= image.width) {
            throw InputError(prefix + "point " + std::to_string(k) + "'s pixel (row " +
                             std::to_string(p.i) + ", column " + std::to_string(p.j) +
                             ") is outside the image");
        }
    }
}

// The line buffer is sized for the longest forms; `end` leaves room for the separator after the
// number even if to_chars ever failed (it returns `end` then).
template <typename Number>
char* put(char* out, char* end, Number value) {
    return std::to_chars(out, end, value).ptr;
}

std::string formatChecked(const Scene& scene) {
    const Image& image = scene.image;
    const std::size_t bytesPerSample = image.maxval > 255 ? 2 : 1;
    const std::size_t samples = image.rgb.size();
    std::string out;
    // About 50 bytes a point for the thesis's clouds; the string grows if they are longer.
    out.reserve(64 + scene.points.size() * 56 + samples * bytesPerSample);
    out += "P6\n#time=";
    out += std::to_string(scene.timestamp);
    out += "\n#pointcount=";
    out += std::to_string(scene.points.size());
    out += '\n';

    char line[kMaxPointLineBytes + 8];
    char* const end = line + sizeof line - 2;
    for (const Point& p : scene.points) {
        char* q = line;
        *q++ = '#';
        for (const float value : {p.x, p.y, p.z, p.r, p.g, p.b}) {
            q = put(q, end, value);
            *q++ = ' ';
        }
        q = put(q, end, p.i);
        *q++ = ' ';
        q = put(q, end, p.j);
        *q++ = ' ';
        q = put(q, end, p.d);
        *q++ = '\n';
        out.append(line, q);
    }
    out += std::to_string(image.width);
    out += ' ';
    out += std::to_string(image.height);
    out += '\n';
    out += std::to_string(image.maxval);
    out += '\n';

    const std::size_t start = out.size();
    out.resize(start + samples * bytesPerSample);
    char* pixels = out.data() + start;
    if (bytesPerSample == 1) {
        for (std::size_t k = 0; k < samples; ++k) pixels[k] = static_cast<char>(image.rgb[k]);
    } else {
        for (std::size_t k = 0; k < samples; ++k) {  // Netpbm: most significant byte first
            pixels[2 * k] = static_cast<char>(image.rgb[k] >> 8);
            pixels[2 * k + 1] = static_cast<char>(image.rgb[k] & 0xff);
        }
    }
    return out;
}

}  // namespace

std::string formatDataSet(const Scene& scene) {
    checkWritable(scene, "scene");
    return formatChecked(scene);
}

void writeDataSet(const Scene& scene, const std::filesystem::path& path,
                  const WriteOptions& options) {
    checkWritable(scene, path.string());
    writeFileAtomically(path, formatChecked(scene), options.overwrite);
}

std::filesystem::path writeDataSetNumbered(const Scene& scene, const std::filesystem::path& folder) {
    checkWritable(scene, (folder / std::to_string(scene.timestamp)).string() + ".ppm");
    OutputSet file(folder, std::to_string(scene.timestamp));
    file.add(".ppm", formatChecked(scene));
    return file.place().front();
}

}  // namespace landsite
