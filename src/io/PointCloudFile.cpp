#include "landsite/io/PointCloudFile.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "Open3dCloud.h"
#include "landsite/core/Error.h"
#include "landsite/core/Module.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/DepthScene.h"
#include "landsite/io/InputFile.h"
#include "landsite/io/InputText.h"

namespace landsite {
namespace {

constexpr std::int64_t kMaxPoints = 100'000'000;
// Open3D reads a PCD header with fgets into 1,024 bytes, so a longer line comes to it in pieces, each
// read as a line of its own: a comment's tail could set its point count.
constexpr std::size_t kMaxPcdHeaderLine = 1022;  // bytes before the newline
constexpr std::int64_t kMaxImageSide = 1 << 15;  // as the thesis format's reader

[[noreturn]] void fail(const std::string& name, int line, const std::string& what) {
    throw InputError(name + (line > 0 ? ": line " + std::to_string(line) : std::string()) + ": " + what);
}

std::vector<std::string> words(std::string_view line) {
    std::vector<std::string> out;
    std::size_t k = 0;
    while (k < line.size()) {
        while (k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r')) ++k;
        const std::size_t start = k;
        while (k < line.size() && line[k] != ' ' && line[k] != '\t' && line[k] != '\r') ++k;
        if (k > start) out.emplace_back(line.substr(start, k - start));
    }
    return out;
}

bool wholeNumber(const std::string& text, std::int64_t& value) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size();
}

std::int64_t count(const std::string& text, const std::string& name, int line, const char* what, std::int64_t lo,
                   std::int64_t hi) {
    std::int64_t v = 0;
    if (!wholeNumber(text, v)) fail(name, line, std::string(what) + " must be a whole number, got " + quotedInput(text));
    if (v < lo || v > hi)
        fail(name, line, std::string(what) + " must be " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + quotedInput(text));
    return v;
}

// The header's lines, one at a time, with their numbers; the offset after the current one.
class HeaderLines {
public:
    explicit HeaderLines(std::string_view file) : file_(file) {}
    bool next(std::string_view& line) {
        if (offset_ >= file_.size()) return false;
        const std::size_t end = file_.find('\n', offset_);
        if (end == std::string_view::npos) {
            line = file_.substr(offset_);
            offset_ = file_.size();
        } else {
            line = file_.substr(offset_, end - offset_);
            offset_ = end + 1;
        }
        ++number_;
        return true;
    }
    int number() const { return number_; }
    std::size_t offset() const { return offset_; }

private:
    std::string_view file_;
    std::size_t offset_ = 0;
    int number_ = 0;
};

// "time=<s>" and "zd=<z * d>" in landsite's comment lines; other words are left alone.
void readLandsiteComment(const std::vector<std::string>& w, std::size_t first, std::int64_t& time, double& zd) {
    for (std::size_t k = first; k < w.size(); ++k) {
        if (w[k].rfind("time=", 0) == 0) wholeNumber(w[k].substr(5), time);
        if (w[k].rfind("zd=", 0) == 0) {
            double v = 0;
            const auto [end, ec] = std::from_chars(w[k].data() + 3, w[k].data() + w[k].size(), v);
            if (ec == std::errc() && end == w[k].data() + w[k].size() && std::isfinite(v) && v > 0) zd = v;
        }
    }
}

int fieldIndex(const std::vector<std::string>& fields, const char* name) {
    const auto it = std::find(fields.begin(), fields.end(), name);
    return it == fields.end() ? -1 : static_cast<int>(it - fields.begin());
}

std::int32_t disparityOf(float z, double zd) {
    if (!(zd > 0) || !(z > 0)) return 0;
    const double d = zd / z;
    return d < 2.0e9 ? static_cast<std::int32_t>(std::lround(d)) : 0;
}

// The median z * d of the points with a disparity: what a reader needs to give them back.
double medianDepthTimesDisparity(const Scene& scene) {
    std::vector<double> products;
    for (const Point& p : scene.points)
        if (p.d > 0 && p.z > 0 && std::isfinite(p.z)) products.push_back(static_cast<double>(p.z) * p.d);
    if (products.empty()) return 0;
    std::nth_element(products.begin(), products.begin() + products.size() / 2, products.end());
    return products[products.size() / 2];
}

std::uint8_t toByte(float v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

const char* toString(CloudFormat format) {
    switch (format) {
        case CloudFormat::DataSet: return "the thesis's data set";
        case CloudFormat::Pcd: return "PCD";
        case CloudFormat::Ply: return "PLY";
        case CloudFormat::DepthScene: return "a depth scene";
    }
    return "?";
}

CloudFormat sniffCloudFormat(std::string_view head, const std::string& name) {
    if (head.substr(0, 2) == "P6") return CloudFormat::DataSet;
    if (head.substr(0, 4) == "ply\n" || head.substr(0, 5) == "ply\r\n") return CloudFormat::Ply;
    if (head.substr(0, std::strlen(kDepthSceneMagic)) == kDepthSceneMagic) return CloudFormat::DepthScene;
    // PCL writes "# .PCD v0.7 ..." first; the comment is optional, VERSION or FIELDS then opens it.
    HeaderLines lines(head);
    std::string_view line;
    while (lines.next(line) && lines.number() < 20) {
        const std::vector<std::string> w = words(line);
        if (w.empty() || w[0][0] == '#') {
            if (line.find(".PCD") != std::string_view::npos) return CloudFormat::Pcd;
            continue;
        }
        if (w[0] == "VERSION" || w[0] == "FIELDS") return CloudFormat::Pcd;
        break;
    }
    throw InputError(name + ": not a point cloud landsite reads (the thesis's data set, PCD, PLY or a depth scene)");
}

std::size_t PcdHeader::pointBytes() const {
    std::size_t bytes = 0;
    for (std::size_t k = 0; k < sizes.size(); ++k) bytes += static_cast<std::size_t>(sizes[k]) * counts[k];
    return bytes;
}

PcdHeader parsePcdHeader(std::string_view file, const std::string& name) {
    PcdHeader h;
    HeaderLines lines(file);
    std::string_view line;
    bool has_width = false, has_height = false, has_points = false, has_data = false, has_size = false, has_type = false;
    // Open3D reads the header itself and takes its point count from a POINTS line, or from a HEIGHT
    // line times the WIDTH before it; without either, its count is whatever its memory held, and it
    // allocates that many points. So each of them is given once, and the count as Open3D reads it.
    bool height_after_width = false;
    bool has_fields = false, has_count = false;
    const auto once = [&](bool& seen, const std::string& key, int n) {
        if (seen) fail(name, n, "a second " + key + " line");
        seen = true;
    };
    while (!has_data && lines.next(line)) {
        const int n = lines.number();
        if (line.size() > kMaxPcdHeaderLine)
            fail(name, n, "a header line longer than " + std::to_string(kMaxPcdHeaderLine) + " bytes");
        const std::vector<std::string> w = words(line);
        if (w.empty()) continue;
        if (w[0][0] == '#') {
            if (w[0] == "#" && w.size() > 2 && w[1] == "landsite") readLandsiteComment(w, 2, h.timestamp, h.zd);
            continue;
        }
        const std::string& key = w[0];
        const std::vector<std::string> values(w.begin() + 1, w.end());
        if (key == "VERSION") {
        } else if (key == "FIELDS") {
            once(has_fields, key, n);
            if (values.empty()) fail(name, n, "FIELDS names no field");
            h.fields = values;
        } else if (key == "SIZE" || key == "COUNT") {
            once(key == "SIZE" ? has_size : has_count, key, n);
            std::vector<int>& out = key == "SIZE" ? h.sizes : h.counts;
            for (const std::string& v : values)
                out.push_back(static_cast<int>(count(v, name, n, key == "SIZE" ? "a field's SIZE" : "a field's COUNT", 1,
                                                     key == "SIZE" ? 8 : 1 << 16)));
        } else if (key == "TYPE") {
            once(has_type, key, n);
            for (const std::string& v : values) {
                if (v.size() != 1 || std::string("FUI").find(v[0]) == std::string::npos)
                    fail(name, n, "unknown field TYPE " + quotedInput(v) + " (F, U or I)");
                h.types.push_back(v[0]);
            }
        } else if (key == "WIDTH") {
            once(has_width, key, n);
            if (values.size() != 1) fail(name, n, "WIDTH takes one number");
            h.width = count(values[0], name, n, "WIDTH", 0, kMaxPoints);
        } else if (key == "HEIGHT") {
            once(has_height, key, n);
            if (values.size() != 1) fail(name, n, "HEIGHT takes one number");
            h.height = count(values[0], name, n, "HEIGHT", 1, kMaxPoints);
            height_after_width = has_width;
        } else if (key == "VIEWPOINT") {
        } else if (key == "POINTS") {
            once(has_points, key, n);
            if (values.size() != 1) fail(name, n, "POINTS takes one number");
            h.points = count(values[0], name, n, "POINTS", 0, kMaxPoints);
        } else if (key == "DATA") {
            if (values.size() != 1) fail(name, n, "DATA takes one word: ascii, binary or binary_compressed");
            if (values[0] == "ascii") h.data = PcdHeader::Data::Ascii;
            else if (values[0] == "binary") h.data = PcdHeader::Data::Binary;
            else if (values[0] == "binary_compressed") h.data = PcdHeader::Data::BinaryCompressed;
            else fail(name, n, "unknown DATA " + quotedInput(values[0]) + " (ascii, binary or binary_compressed)");
            has_data = true;
        } else {
            fail(name, n, "unknown header line " + quotedInput(key));
        }
    }
    if (!has_data) fail(name, 0, "the header has no DATA line");
    const int data_line = lines.number();
    h.data_offset = lines.offset();
    const std::size_t fields = h.fields.size();
    if (fields == 0) fail(name, 0, "the header has no FIELDS line");
    if (!has_size || !has_type) fail(name, 0, "the header needs SIZE and TYPE lines");
    if (h.counts.empty()) h.counts.assign(fields, 1);
    if (h.sizes.size() != fields || h.types.size() != fields || h.counts.size() != fields)
        fail(name, 0, std::to_string(fields) + " FIELDS but " + std::to_string(h.sizes.size()) + " SIZE, " +
                          std::to_string(h.types.size()) + " TYPE and " + std::to_string(h.counts.size()) + " COUNT entries");
    for (std::size_t k = 0; k < fields; ++k) {
        const int s = h.sizes[k];
        const bool ok = h.types[k] == 'F' ? (s == 4 || s == 8) : (s == 1 || s == 2 || s == 4 || s == 8);
        if (!ok)
            fail(name, 0, "field " + quotedInput(h.fields[k]) + ": TYPE " + h.types[k] + " cannot have SIZE " + std::to_string(s));
    }
    for (const char* axis : {"x", "y", "z"}) {
        const int k = fieldIndex(h.fields, axis);
        if (k < 0) fail(name, 0, std::string("no field ") + axis + " (a cloud needs x y z)");
        if (h.types[k] != 'F' || h.counts[k] != 1) fail(name, 0, std::string("field ") + axis + " must be one float");
    }
    if (!has_width) fail(name, 0, "the header has no WIDTH line");
    if (!has_points && !height_after_width) fail(name, 0, "the header gives no point count (a POINTS line, or HEIGHT after WIDTH)");
    if (h.width * h.height > kMaxPoints) fail(name, 0, "WIDTH x HEIGHT is more than 1e8 points");
    if (!has_points) h.points = h.width * h.height;
    if (h.points != h.width * h.height)
        fail(name, 0, "POINTS " + std::to_string(h.points) + " is not WIDTH x HEIGHT = " + std::to_string(h.width * h.height));
    if (h.organised() && (h.width > kMaxImageSide || h.height > kMaxImageSide))
        fail(name, 0, "an organised cloud of " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                          " is larger than the image limit of " + std::to_string(kMaxImageSide) + " a side");

    // The data must be able to hold what the header says, or Open3D pads the cloud with zeros.
    const std::size_t left = file.size() - h.data_offset;
    const std::size_t needed = static_cast<std::size_t>(h.points) * h.pointBytes();
    if (h.data == PcdHeader::Data::Binary && left < needed)
        fail(name, 0, "truncated: " + std::to_string(h.points) + " points need " + std::to_string(needed) +
                          " bytes of binary data, the file has " + std::to_string(left));
    if (h.data == PcdHeader::Data::BinaryCompressed && h.points > 0) {
        if (left < 8) fail(name, 0, "truncated: no compressed block after DATA binary_compressed");
        std::uint32_t compressed = 0, uncompressed = 0;
        std::memcpy(&compressed, file.data() + h.data_offset, 4);
        std::memcpy(&uncompressed, file.data() + h.data_offset + 4, 4);
        if (compressed > left - 8)
            fail(name, 0, "the compressed block says " + std::to_string(compressed) + " bytes, the file has " +
                              std::to_string(left - 8) + " after it");
        if (uncompressed != needed)
            fail(name, 0, "the compressed block unpacks to " + std::to_string(uncompressed) + " bytes, " +
                              std::to_string(h.points) + " points need " + std::to_string(needed));
    }
    if (h.data == PcdHeader::Data::Ascii) {
        std::size_t per_line = 0;
        for (int c : h.counts) per_line += static_cast<std::size_t>(c);
        HeaderLines data(file.substr(h.data_offset));
        std::int64_t rows = 0;
        while (rows < h.points && data.next(line)) {
            const std::size_t got = words(line).size();
            if (got == 0) continue;
            if (got != per_line)
                fail(name, data_line + data.number(), "a point needs " + std::to_string(per_line) + " values, this line has " +
                                                          std::to_string(got));
            ++rows;
        }
        if (rows < h.points)
            fail(name, 0, "truncated: POINTS says " + std::to_string(h.points) + ", the data has " + std::to_string(rows) +
                              " lines");
    }
    return h;
}

PlyHeader parsePlyHeader(std::string_view file, const std::string& name) {
    PlyHeader h;
    HeaderLines lines(file);
    std::string_view line;
    if (!lines.next(line) || words(line) != std::vector<std::string>{"ply"}) fail(name, 1, "not a PLY file");
    bool has_format = false, ended = false, in_vertex = false, vertex_first = false, seen_element = false;
    std::size_t vertex_bytes = 0;
    bool vertex_has_list = false;
    while (!ended && lines.next(line)) {
        const int n = lines.number();
        const std::vector<std::string> w = words(line);
        if (w.empty()) continue;
        if (w[0] == "comment" || w[0] == "obj_info") {
            if (w.size() > 2 && w[1] == "landsite") {
                readLandsiteComment(w, 2, h.timestamp, h.zd);
                if (w[2] == "organised" && w.size() == 5) {
                    h.organised_width = count(w[3], name, n, "the organised width", 1, kMaxImageSide);
                    h.organised_height = count(w[4], name, n, "the organised height", 1, kMaxImageSide);
                }
            }
        } else if (w[0] == "format") {
            if (w.size() != 3 || w[2] != "1.0") fail(name, n, "expected 'format <kind> 1.0'");
            if (w[1] == "ascii") h.data = PlyHeader::Data::Ascii;
            else if (w[1] == "binary_little_endian") h.data = PlyHeader::Data::BinaryLittleEndian;
            else if (w[1] == "binary_big_endian") h.data = PlyHeader::Data::BinaryBigEndian;
            else fail(name, n, "unknown format " + quotedInput(w[1]));
            has_format = true;
        } else if (w[0] == "element") {
            if (w.size() != 3) fail(name, n, "expected 'element <name> <count>'");
            in_vertex = w[1] == "vertex";
            if (in_vertex) {
                h.vertices = count(w[2], name, n, "the vertex count", 0, kMaxPoints);
                vertex_first = !seen_element;
            } else {
                count(w[2], name, n, "an element count", 0, std::numeric_limits<std::int32_t>::max());
            }
            seen_element = true;
        } else if (w[0] == "property") {
            if (!seen_element) fail(name, n, "a property before any element");
            static const std::vector<std::pair<std::string, int>> kTypes = {
                {"char", 1}, {"uchar", 1}, {"int8", 1}, {"uint8", 1}, {"short", 2}, {"ushort", 2}, {"int16", 2},
                {"uint16", 2}, {"int", 4}, {"uint", 4}, {"int32", 4}, {"uint32", 4}, {"float", 4}, {"float32", 4},
                {"double", 8}, {"float64", 8}};
            const auto size_of = [&](const std::string& t) {
                for (const auto& [type, size] : kTypes)
                    if (type == t) return size;
                fail(name, n, "unknown property type " + quotedInput(t));
            };
            if (w.size() == 5 && w[1] == "list") {
                size_of(w[2]);
                size_of(w[3]);
                if (in_vertex) vertex_has_list = true;
            } else if (w.size() == 3) {
                const int size = size_of(w[1]);
                if (in_vertex) {
                    h.properties.push_back(w[2]);
                    h.property_sizes.push_back(size);
                    vertex_bytes += static_cast<std::size_t>(size);
                }
            } else {
                fail(name, n, "expected 'property <type> <name>' or 'property list <type> <type> <name>'");
            }
        } else if (w[0] == "end_header") {
            ended = true;
        } else {
            fail(name, n, "unknown header line " + quotedInput(w[0]));
        }
    }
    if (!ended) fail(name, 0, "the header has no end_header line");
    if (!has_format) fail(name, 0, "the header has no format line");
    h.data_offset = lines.offset();
    for (const char* axis : {"x", "y", "z"})
        if (std::find(h.properties.begin(), h.properties.end(), axis) == h.properties.end())
            fail(name, 0, std::string("the vertex element has no property ") + axis);
    if (h.organised_width > 0 && h.organised_width * h.organised_height != h.vertices)
        fail(name, 0, "organised " + std::to_string(h.organised_width) + "x" + std::to_string(h.organised_height) +
                          " but " + std::to_string(h.vertices) + " vertices");
    const std::size_t left = file.size() - h.data_offset;
    if (h.data != PlyHeader::Data::Ascii && vertex_first && !vertex_has_list &&
        left < static_cast<std::size_t>(h.vertices) * vertex_bytes)
        fail(name, 0, "truncated: " + std::to_string(h.vertices) + " vertices need " +
                          std::to_string(static_cast<std::size_t>(h.vertices) * vertex_bytes) + " bytes, the file has " +
                          std::to_string(left));
    return h;
}

Scene sceneFromCloud(const DecodedCloud& cloud, std::int64_t width, std::int64_t height, std::int64_t timestamp,
                     double zd, const std::array<double, 3>& up_in, int max_side) {
    const std::size_t n = cloud.xyz.size() / 3;
    const bool coloured = cloud.rgb.size() == 3 * n;
    const auto colour = [&](std::size_t k, int c) -> float { return coloured ? cloud.rgb[3 * k + c] : 255.0f; };
    const auto finite = [&](std::size_t k) {
        return std::isfinite(cloud.xyz[3 * k]) && std::isfinite(cloud.xyz[3 * k + 1]) && std::isfinite(cloud.xyz[3 * k + 2]);
    };
    // Point k of the cloud on pixel (i, j).
    const auto pointAt = [&](std::size_t k, int i, int j) {
        Point p;
        p.x = cloud.xyz[3 * k];
        p.y = cloud.xyz[3 * k + 1];
        p.z = cloud.xyz[3 * k + 2];
        p.r = colour(k, 0);
        p.g = colour(k, 1);
        p.b = colour(k, 2);
        p.i = i;
        p.j = j;
        p.d = disparityOf(p.z, zd);
        return p;
    };
    Scene scene;
    scene.timestamp = timestamp;
    if (width > 0 && width * height == static_cast<std::int64_t>(n)) {
        scene.image = Image(static_cast<int>(width), static_cast<int>(height));
        for (std::size_t k = 0; k < n; ++k) {
            for (int c = 0; c < 3; ++c) scene.image.rgb[3 * k + c] = static_cast<std::uint16_t>(colour(k, c));
            if (!finite(k)) continue;
            scene.points.push_back(pointAt(k, static_cast<int>(k / static_cast<std::size_t>(width)),
                                           static_cast<int>(k % static_cast<std::size_t>(width))));
        }
        return scene;
    }
    // Unorganised: seen straight down the vertical, image x along the camera's x (or y, for an up
    // near x) with x's part along up taken out, image y across both: for up = z, the camera's view.
    double up[3] = {up_in[0], up_in[1], up_in[2]};
    const double norm = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
    for (double& v : up) v /= norm > 0 ? norm : 1;
    double a[3] = {1, 0, 0};
    if (std::abs(up[0]) > 0.9) a[0] = 0, a[1] = 1;
    const double along = a[0] * up[0] + a[1] * up[1] + a[2] * up[2];
    for (int c = 0; c < 3; ++c) a[c] -= along * up[c];
    const double an = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (double& v : a) v /= an;
    const double b[3] = {up[1] * a[2] - up[2] * a[1], up[2] * a[0] - up[0] * a[2], up[0] * a[1] - up[1] * a[0]};
    std::vector<std::size_t> used;
    double lo_u = INFINITY, hi_u = -INFINITY, lo_v = INFINITY, hi_v = -INFINITY;
    const auto across = [&](std::size_t k, const double* axis) {
        return cloud.xyz[3 * k] * axis[0] + cloud.xyz[3 * k + 1] * axis[1] + cloud.xyz[3 * k + 2] * axis[2];
    };
    for (std::size_t k = 0; k < n; ++k) {
        if (!finite(k)) continue;
        used.push_back(k);
        lo_u = std::min(lo_u, across(k, a));
        hi_u = std::max(hi_u, across(k, a));
        lo_v = std::min(lo_v, across(k, b));
        hi_v = std::max(hi_v, across(k, b));
    }
    if (used.empty()) {
        scene.image = Image(1, 1);
        return scene;
    }
    // About one point a pixel, so that the picture is not a sprinkle of dots, and at most
    // `max_side` pixels on the long side.
    const double span = std::max({hi_u - lo_u, hi_v - lo_v, 1e-6});
    const double area = std::max(hi_u - lo_u, 1e-6) * std::max(hi_v - lo_v, 1e-6);
    const double pixel = std::max(span / (max_side - 1), std::sqrt(area / static_cast<double>(used.size())));
    const int w = std::max(1, static_cast<int>(std::floor((hi_u - lo_u) / pixel)) + 1);
    const int h = std::max(1, static_cast<int>(std::floor((hi_v - lo_v) / pixel)) + 1);
    scene.image = Image(w, h);
    for (const std::size_t k : used) {
        const Point p = pointAt(k, std::min(h - 1, static_cast<int>((across(k, b) - lo_v) / pixel)),
                                std::min(w - 1, static_cast<int>((across(k, a) - lo_u) / pixel)));
        const std::size_t at = 3 * (static_cast<std::size_t>(p.i) * w + p.j);
        scene.image.rgb[at] = static_cast<std::uint16_t>(p.r);
        scene.image.rgb[at + 1] = static_cast<std::uint16_t>(p.g);
        scene.image.rgb[at + 2] = static_cast<std::uint16_t>(p.b);
        scene.points.push_back(p);
    }
    return scene;
}

namespace {

// The first bytes of the file, enough to tell its format.
std::string readHead(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot be read");
    std::string bytes(4096, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    return bytes;
}

DecodedCloud decodeWithOpen3d(const std::filesystem::path& path, const char* format) {
    // Looked up once, whichever thread reads first (the viewer loads off its window's thread).
    struct Module {
        DecodeCloudFn decode = nullptr;
        std::string missing;
    };
    static const Module module = [] {
        Module m;
        m.decode = reinterpret_cast<DecodeCloudFn>(findModuleEntry(kOpen3dModuleName, kDecodeCloudEntry, m.missing));
        return m;
    }();
    const DecodeCloudFn decode = module.decode;
    if (!decode) throw InputError(path.string() + ": reading " + format + " needs " + module.missing);
    DecodedCloud cloud;
    std::string error;
    if (!decode(path.c_str(), format, &cloud, &error)) throw InputError(path.string() + ": " + error);
    return cloud;
}

// Each point's int32 "disparity" field, straight from binary data laid out as `stride` bytes a
// point with the field at `offset`: what landsite's writers add and Open3D leaves out.
void readDisparities(std::string_view data, std::size_t stride, std::size_t offset, Scene& scene, std::int64_t width) {
    for (Point& p : scene.points) {
        const std::size_t k = width > 0 ? static_cast<std::size_t>(p.i) * width + p.j : 0;
        if (width <= 0 || (k + 1) * stride > data.size()) return;
        std::int32_t d = 0;
        std::memcpy(&d, data.data() + k * stride + offset, 4);
        p.d = d;
    }
}

std::int64_t modificationTime(const std::filesystem::path& path) {
    struct stat info {};
    return ::stat(path.c_str(), &info) == 0 ? static_cast<std::int64_t>(info.st_mtime) : 0;
}

}  // namespace

bool isSceneFileName(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".ppm" || ext == ".pcd" || ext == ".ply" || ext == ".depth";
}

Scene readScene(const std::filesystem::path& path, const std::array<double, 3>& up) {
    const std::string name = path.string();
    requireRegularFile(path, "a point cloud");
    const CloudFormat format = sniffCloudFormat(readHead(path), name);
    if (format == CloudFormat::DataSet) return readDataSet(path);  // its own reader, at its own speed
    const std::string file = readInputFile(path, "a point cloud");
    switch (format) {
        case CloudFormat::DataSet: break;
        case CloudFormat::DepthScene: return readDepthScene(path, file);
        case CloudFormat::Pcd: {
            const PcdHeader h = parsePcdHeader(file, name);
            const DecodedCloud cloud = decodeWithOpen3d(path, "pcd");
            if (static_cast<std::int64_t>(cloud.xyz.size() / 3) != h.points)
                throw InputError(name + ": Open3D read " + std::to_string(cloud.xyz.size() / 3) + " points, the header says " +
                                 std::to_string(h.points));
            Scene scene = sceneFromCloud(cloud, h.organised() ? h.width : 0, h.height,
                                         h.timestamp ? h.timestamp : modificationTime(path), h.zd, up);
            const int field = fieldIndex(h.fields, "disparity");
            if (field >= 0 && h.data == PcdHeader::Data::Binary && h.organised() && h.types[field] == 'I' &&
                h.sizes[field] == 4 && h.counts[field] == 1) {
                std::size_t offset = 0;
                for (int f = 0; f < field; ++f) offset += static_cast<std::size_t>(h.sizes[f]) * h.counts[f];
                readDisparities(std::string_view(file).substr(h.data_offset), h.pointBytes(), offset, scene, h.width);
            }
            return scene;
        }
        case CloudFormat::Ply: {
            const PlyHeader h = parsePlyHeader(file, name);
            const DecodedCloud cloud = decodeWithOpen3d(path, "ply");
            if (static_cast<std::int64_t>(cloud.xyz.size() / 3) != h.vertices)
                throw InputError(name + ": Open3D read " + std::to_string(cloud.xyz.size() / 3) + " vertices, the header says " +
                                 std::to_string(h.vertices));
            Scene scene = sceneFromCloud(cloud, h.organised_width, h.organised_height,
                                         h.timestamp ? h.timestamp : modificationTime(path), h.zd, up);
            const auto field = std::find(h.properties.begin(), h.properties.end(), "disparity");
            const std::size_t index = static_cast<std::size_t>(field - h.properties.begin());
            if (field != h.properties.end() && h.data == PlyHeader::Data::BinaryLittleEndian &&
                h.property_sizes[index] == 4) {
                std::size_t offset = 0, stride = 0;
                for (std::size_t f = 0; f < h.property_sizes.size(); ++f) {
                    if (f < index) offset += static_cast<std::size_t>(h.property_sizes[f]);
                    stride += static_cast<std::size_t>(h.property_sizes[f]);
                }
                readDisparities(std::string_view(file).substr(h.data_offset), stride, offset, scene, h.organised_width);
            }
            return scene;
        }
    }
    throw InputError(name + ": unknown format");
}

namespace {

// Every pixel's point (or none): an organised file holds one a pixel.
std::vector<const Point*> pointsByPixel(const Scene& scene, const char* format) {
    std::vector<const Point*> at(static_cast<std::size_t>(scene.width()) * scene.height(), nullptr);
    for (const Point& p : scene.points) {
        if (p.i < 0 || p.j < 0 || p.i >= scene.height() || p.j >= scene.width())
            throw InputError(std::string("cannot write ") + format + ": a point lies outside the image, at pixel (" +
                             std::to_string(p.i) + ", " + std::to_string(p.j) + ")");
        const Point*& slot = at[static_cast<std::size_t>(p.i) * scene.width() + p.j];
        if (slot)
            throw InputError(std::string("cannot write ") + format + ": two points on pixel (" + std::to_string(p.i) + ", " +
                             std::to_string(p.j) + "); an organised cloud holds one a pixel");
        slot = &p;
    }
    return at;
}

// 8-bit colour of pixel k: its point's, else the image's (scaled from maxval).
std::array<std::uint8_t, 3> pixelColour(const Scene& scene, const Point* p, std::size_t k) {
    if (p) return {toByte(p->r * 255.0f / scene.image.maxval), toByte(p->g * 255.0f / scene.image.maxval),
                   toByte(p->b * 255.0f / scene.image.maxval)};
    std::array<std::uint8_t, 3> c{};
    for (int ch = 0; ch < 3; ++ch) c[ch] = toByte(scene.image.rgb[3 * k + ch] * 255.0f / scene.image.maxval);
    return c;
}

template <typename T>
void put(std::string& out, T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

}  // namespace

namespace {

// "landsite time=<s> zd=<z * d>": what landsite's writers add to a header's comment.
std::string landsiteComment(const Scene& scene) {
    std::ostringstream text;
    text.precision(17);
    text << "landsite time=" << scene.timestamp;
    if (const double zd = medianDepthTimesDisparity(scene); zd > 0) text << " zd=" << zd;
    return text.str();
}

enum class ColourLayout { PackedFloat, ThreeBytes };  // PCD's rgb field; PLY's red green blue

// Every pixel in scan order: x y z (NaN without a point), its colour, its disparity (0 without).
void appendPixels(std::string& out, const Scene& scene, const std::vector<const Point*>& at, ColourLayout layout) {
    out.reserve(out.size() + 20 * at.size());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t k = 0; k < at.size(); ++k) {
        const Point* p = at[k];
        put(out, p ? p->x : nan);
        put(out, p ? p->y : nan);
        put(out, p ? p->z : nan);
        const auto c = pixelColour(scene, p, k);
        if (layout == ColourLayout::PackedFloat)  // PCL's: the bytes of 0x00RRGGBB read as a float
            put(out, static_cast<std::uint32_t>(c[0]) << 16 | static_cast<std::uint32_t>(c[1]) << 8 | c[2]);
        else
            out.append(reinterpret_cast<const char*>(c.data()), 3);
        put(out, p ? p->d : std::int32_t{0});
    }
}

}  // namespace

std::string formatPcd(const Scene& scene) {
    const std::vector<const Point*> at = pointsByPixel(scene, "PCD");
    std::ostringstream header;
    header << "# .PCD v0.7 - Point Cloud Data file format\n# " << landsiteComment(scene)
           << "\nVERSION 0.7\nFIELDS x y z rgb disparity\nSIZE 4 4 4 4 4\nTYPE F F F F I\nCOUNT 1 1 1 1 1\nWIDTH "
           << scene.width() << "\nHEIGHT " << scene.height() << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << at.size()
           << "\nDATA binary\n";
    std::string out = header.str();
    appendPixels(out, scene, at, ColourLayout::PackedFloat);
    return out;
}

std::string formatPly(const Scene& scene) {
    const std::vector<const Point*> at = pointsByPixel(scene, "PLY");
    std::ostringstream header;
    header << "ply\nformat binary_little_endian 1.0\ncomment " << landsiteComment(scene) << "\ncomment landsite organised "
           << scene.width() << ' ' << scene.height() << "\nelement vertex " << at.size()
           << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
              "property uchar blue\nproperty int disparity\nend_header\n";
    std::string out = header.str();
    appendPixels(out, scene, at, ColourLayout::ThreeBytes);
    return out;
}

}  // namespace landsite
