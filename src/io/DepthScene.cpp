#include "landsite/io/DepthScene.h"

#include <sys/stat.h>

#include <charconv>
#include <cmath>
#include <sstream>

#include "landsite/core/Error.h"
#include "landsite/io/InputText.h"

namespace landsite {
namespace {

double positive(const std::string& value, const std::string& where, const std::string& key) {
    double v = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(v) || v <= 0)
        throw InputError(where + ": " + key + " must be a positive number, got " + quotedInput(value));
    return v;
}

double finiteNumber(const std::string& value, const std::string& where, const std::string& key) {
    double v = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(v))
        throw InputError(where + ": " + key + " must be a number, got " + quotedInput(value));
    return v;
}

std::uint16_t sample(const DecodedImage& image, std::size_t pixel, int channel) {
    const std::size_t k = pixel * image.channels + channel;
    return image.bits == 16 ? image.words[k] : image.bytes[k];
}

}  // namespace

DepthSceneFile parseDepthSceneFile(const std::string& text, const std::string& name, const std::filesystem::path& folder) {
    DepthSceneFile f;
    std::istringstream in(text);
    std::string line;
    int number = 0;
    bool magic = false, has_fx = false, has_fy = false, has_cx = false, has_cy = false;
    while (std::getline(in, line)) {
        ++number;
        const std::string where = name + ": line " + std::to_string(number);
        const std::string content(trimmed(line));
        if (!magic) {
            if (content.empty()) continue;
            if (content != kDepthSceneMagic) throw InputError(where + ": expected '" + std::string(kDepthSceneMagic) + "'");
            magic = true;
            continue;
        }
        const std::string without_comment(trimmed(content.substr(0, content.find('#'))));
        if (without_comment.empty()) continue;
        const std::size_t eq = without_comment.find('=');
        if (eq == std::string::npos) throw InputError(where + ": expected 'key = value'");
        const std::string key(trimmed(without_comment.substr(0, eq)));
        const std::string value(trimmed(without_comment.substr(eq + 1)));
        if (key == "depth" || key == "color") {
            if (value.empty()) throw InputError(where + ": " + key + " names no file");
            // Control bytes are no file name anyone means, and would reach the message raw.
            for (const char c : value)
                if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
                    throw InputError(where + ": " + key + " = " + quotedInput(value) + " is not a file name");
            (key == "depth" ? f.depth : f.color) = folder / value;
        } else if (key == "fx") {
            f.fx = positive(value, where, key), has_fx = true;
        } else if (key == "fy") {
            f.fy = positive(value, where, key), has_fy = true;
        } else if (key == "cx") {
            f.cx = finiteNumber(value, where, key), has_cx = true;
        } else if (key == "cy") {
            f.cy = finiteNumber(value, where, key), has_cy = true;
        } else if (key == "depth_scale") {
            f.depth_scale = positive(value, where, key);
        } else if (key == "baseline") {
            f.baseline = positive(value, where, key);
        } else if (key == "time") {
            std::int64_t t = 0;
            const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), t);
            if (ec != std::errc() || end != value.data() + value.size())
                throw InputError(where + ": time must be whole seconds, got " + quotedInput(value));
            f.time = t;
        } else {
            throw InputError(where + ": unknown key " + quotedInput(key) +
                             " (depth, color, fx, fy, cx, cy, depth_scale, baseline, time)");
        }
    }
    if (!magic) throw InputError(name + ": empty; a depth scene starts '" + std::string(kDepthSceneMagic) + "'");
    if (f.depth.empty()) throw InputError(name + ": no 'depth = FILE' line");
    if (!has_fx || !has_fy || !has_cx || !has_cy) throw InputError(name + ": fx, fy, cx and cy are all needed");
    return f;
}

Scene sceneFromDepth(const DecodedImage& depth, const DecodedImage* color, const DepthSceneFile& spec,
                     const std::string& name) {
    if (depth.bits != 16 || depth.channels != 1)
        throw InputError(name + ": the depth image must be a 16-bit single-channel PNG, " + spec.depth.string() + " is " +
                         std::to_string(depth.bits) + "-bit with " + std::to_string(depth.channels) + " channels");
    if (color && (color->width != depth.width || color->height != depth.height))
        throw InputError(name + ": the colour image is " + std::to_string(color->width) + "x" + std::to_string(color->height) +
                         ", the depth image " + std::to_string(depth.width) + "x" + std::to_string(depth.height));
    Scene scene;
    scene.timestamp = spec.time;
    const int maxval = color && color->bits == 16 ? 65535 : 255;
    scene.image = Image(depth.width, depth.height, maxval);
    const std::size_t pixels = static_cast<std::size_t>(depth.width) * depth.height;
    for (std::size_t k = 0; k < pixels; ++k) {
        std::uint16_t rgb[3] = {static_cast<std::uint16_t>(maxval), static_cast<std::uint16_t>(maxval),
                                static_cast<std::uint16_t>(maxval)};
        if (color) {
            for (int c = 0; c < 3; ++c) rgb[c] = sample(*color, k, color->channels >= 3 ? c : 0);
        }
        for (int c = 0; c < 3; ++c) scene.image.rgb[3 * k + c] = rgb[c];
        const std::uint16_t units = depth.words[k];
        if (units == 0) continue;
        const int i = static_cast<int>(k / static_cast<std::size_t>(depth.width));
        const int j = static_cast<int>(k % static_cast<std::size_t>(depth.width));
        const double z = units / spec.depth_scale;
        Point p;
        p.x = static_cast<float>((j - spec.cx) * z / spec.fx);
        p.y = static_cast<float>((i - spec.cy) * z / spec.fy);
        p.z = static_cast<float>(z);
        p.r = rgb[0];
        p.g = rgb[1];
        p.b = rgb[2];
        p.i = i;
        p.j = j;
        if (spec.baseline > 0) p.d = static_cast<std::int32_t>(std::lround(spec.fx * spec.baseline / z * 256.0));
        scene.points.push_back(p);
    }
    return scene;
}

Scene readDepthScene(const std::filesystem::path& path, const std::string& text) {
    const std::string name = path.string();
    DepthSceneFile spec = parseDepthSceneFile(text, name, path.parent_path());
    // The file the user named comes first, the image it names after it.
    const auto decode = [&](const std::filesystem::path& image) {
        try {
            return decodeImageFile(image);
        } catch (const InputError& e) {
            throw InputError(name + ": " + e.what());
        }
    };
    const DecodedImage depth = decode(spec.depth);
    DecodedImage color;
    if (!spec.color.empty()) color = decode(spec.color);
    if (spec.time == 0) {
        struct stat info {};
        if (::stat(spec.depth.c_str(), &info) == 0) spec.time = info.st_mtime;
    }
    return sceneFromDepth(depth, spec.color.empty() ? nullptr : &color, spec, name);
}

}  // namespace landsite
