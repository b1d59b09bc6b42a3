#pragma once
// The point clouds users have, beside the thesis's data set: PCD (PCL's; ascii, binary and
// binary_compressed), PLY (ascii and binary) and a depth camera's frame (io/DepthScene.h). One
// reader picks the format from the file's first bytes, not its name, and gives a Scene as the
// thesis's files do (docs/dataset-format.md).
//
// Headers are checked here, strictly and before any data is read: Open3D, which decodes the data
// (in the module liblandsite_open3d.so, loaded for the first such file), takes a PCD with a wrong
// point count or an unknown field type without a word. What the checks refuse, and how an
// organised or unorganised cloud becomes a scene with pixels, is in docs/dataset-format.md.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "landsite/core/Scene.h"

namespace landsite {

enum class CloudFormat { DataSet, Pcd, Ply, DepthScene };
const char* toString(CloudFormat format);

// From the first bytes of a file; throws InputError naming `name` and the formats it knows.
CloudFormat sniffCloudFormat(std::string_view head, const std::string& name);

// A PCD header, checked: what the data holds and where it starts.
struct PcdHeader {
    enum class Data { Ascii, Binary, BinaryCompressed };
    std::vector<std::string> fields;
    std::vector<int> sizes, counts;
    std::vector<char> types;  // F, U or I
    std::int64_t width = 0, height = 1, points = 0;
    Data data = Data::Ascii;
    std::size_t data_offset = 0;  // the byte after the DATA line
    std::int64_t timestamp = 0;   // "# landsite time=<s>", which landsite's writer adds; 0: none
    double zd = 0;                // "# landsite zd=<z * d>": a stereo cloud's disparities (below)
    bool organised() const { return height > 1; }
    std::size_t pointBytes() const;
};

// Throws InputError "NAME: line N: ..." for a header that is not PCL's, or whose data cannot be
// what it says (fewer bytes or lines than its points need, a compressed block larger than the file).
PcdHeader parsePcdHeader(std::string_view file, const std::string& name);

struct PlyHeader {
    enum class Data { Ascii, BinaryLittleEndian, BinaryBigEndian };
    Data data = Data::Ascii;
    std::int64_t vertices = 0;
    std::vector<std::string> properties;  // of the vertex element, in order
    std::vector<int> property_sizes;      // their sizes in bytes
    std::size_t data_offset = 0;
    std::int64_t timestamp = 0;            // "comment landsite time=<s>"
    double zd = 0;                         // "comment landsite zd=<z * d>"
    std::int64_t organised_width = 0;      // "comment landsite organised <W> <H>": W x H points
    std::int64_t organised_height = 0;     //   in scan order, one a pixel; 0: unorganised
};

PlyHeader parsePlyHeader(std::string_view file, const std::string& name);

// Points and colours as a decoder gives them, before they become a scene: xyz in metres (NaN where
// an organised cloud has no point), rgb 0..255.
struct DecodedCloud {
    std::vector<float> xyz;  // 3 per point
    std::vector<std::uint8_t> rgb;  // 3 per point, or empty
};

// The scene of a decoded cloud. Organised (width x height > 0): point k is pixel (k / width,
// k mod width), the image is the points' colours. Unorganised: the points seen straight down `up`
// by an orthographic camera whose pixel holds about one point, the image at most `max_side` pixels
// on its long side; each point gets the pixel it falls in. A stereo cloud's depth and disparity share one product z * d (f B in the
// thesis's disparity units): with `zd` > 0 each point's disparity is zd / z, as landsite's writers
// record it; without, disparities are unknown (0) and the analysis assumes its noise model.
Scene sceneFromCloud(const DecodedCloud& cloud, std::int64_t width, std::int64_t height, std::int64_t timestamp,
                     double zd = 0, const std::array<double, 3>& up = {0, 0, 1}, int max_side = 640);

// Whether a file's name says it is a scene landsite reads (.ppm, .pcd, .ply, .depth, any case): what a
// folder's listing offers and a descent's folder plays. Reading still goes by content.
bool isSceneFileName(const std::filesystem::path& path);

// Any of the formats, by content; an unorganised cloud is seen down `up` (the analysis's --up).
// Throws InputError naming the file and what is wrong.
Scene readScene(const std::filesystem::path& path, const std::array<double, 3>& up = {0, 0, 1});

// An organised binary PCD (x y z rgb disparity, W x H of the image, NaN where a pixel has no point)
// and a binary little-endian PLY of the same points, both with the timestamp in a comment. The
// disparity field (int32, 0: none), which Open3D does not read, is read back by readScene from
// binary data; elsewhere the disparities come from zd. Throw
// InputError for a scene with two points on one pixel (an organised file holds one a pixel).
std::string formatPcd(const Scene& scene);
std::string formatPly(const Scene& scene);

}  // namespace landsite
