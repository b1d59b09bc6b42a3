#include "landsite/io/PointCloudFile.h"

#include <gtest/gtest.h>
#include <liblzf/lzf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "common/TempFolder.h"
#include "landsite/core/Error.h"
#include "landsite/io/DataSet.h"

namespace landsite {
namespace {

namespace fs = std::filesystem;
using test::TempFolder;

const float kNan = std::numeric_limits<float>::quiet_NaN();

void write(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// The message readScene throws for `bytes` in a file, or "" when it reads.
std::string readError(const TempFolder& folder, const std::string& bytes, const char* name = "cloud") {
    const fs::path path = folder / name;
    write(path, bytes);
    try {
        (void)readScene(path);
    } catch (const InputError& e) {
        const std::string what = e.what();
        return what.substr(0, path.string().size()) == path.string() ? what.substr(path.string().size()) : what;
    }
    return "";
}

float packedRgb(int r, int g, int b) {
    const std::uint32_t bits = static_cast<std::uint32_t>(r) << 16 | static_cast<std::uint32_t>(g) << 8 | b;
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
}

std::string pcdHeader(const std::string& data, int width = 3, int height = 2, const std::string& type = "F F F F",
                      const std::string& points = "") {
    return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE " + type +
           "\nCOUNT 1 1 1 1\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
           "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + (points.empty() ? std::to_string(width * height) : points) +
           "\nDATA " + data + "\n";
}

struct RawPoint {
    float x, y, z;
    int r, g, b;
};

// As PCL's own test clouds: a 3x2 organised cloud with two pixels that have no point.
const std::vector<RawPoint> kOrganised = {{1, 2, 3, 255, 0, 0},       {kNan, kNan, kNan, 0, 255, 0},
                                          {4, 5, 6, 0, 0, 255},       {7, 8, 9, 10, 20, 30},
                                          {kNan, kNan, kNan, 1, 2, 3}, {1, 1, 1, 9, 9, 9}};

std::string binaryBody(const std::vector<RawPoint>& points) {
    std::string body;
    for (const RawPoint& p : points)
        for (const float v : {p.x, p.y, p.z, packedRgb(p.r, p.g, p.b)}) body.append(reinterpret_cast<const char*>(&v), 4);
    return body;
}

void expectTheOrganisedCloud(const Scene& s) {
    ASSERT_EQ(s.width(), 3);
    ASSERT_EQ(s.height(), 2);
    ASSERT_EQ(s.points.size(), 4u);  // the NaN points are pixels without a point
    const int pixels[4][2] = {{0, 0}, {0, 2}, {1, 0}, {1, 2}};
    const int index[4] = {0, 2, 3, 5};
    for (int k = 0; k < 4; ++k) {
        const Point& p = s.points[k];
        const RawPoint& want = kOrganised[index[k]];
        EXPECT_EQ(p.i, pixels[k][0]);
        EXPECT_EQ(p.j, pixels[k][1]);
        EXPECT_FLOAT_EQ(p.x, want.x);
        EXPECT_FLOAT_EQ(p.z, want.z);
        EXPECT_EQ(p.r, want.r);
        EXPECT_EQ(p.b, want.b);
        EXPECT_EQ(p.d, 0) << "no baseline: the disparity is unknown";
    }
    // The image holds every pixel's colour, with a point or without.
    EXPECT_EQ(s.image.rgb[3 * 1 + 1], 255);
    EXPECT_EQ(s.image.rgb[3 * 4 + 2], 3);
}

TEST(PointCloudFile, TheFormatComesFromTheContentNotTheName) {
    EXPECT_EQ(sniffCloudFormat("P6\n#time=1", "x.pcd"), CloudFormat::DataSet);
    EXPECT_EQ(sniffCloudFormat("ply\nformat ascii 1.0\n", "x.ppm"), CloudFormat::Ply);
    EXPECT_EQ(sniffCloudFormat("# .PCD v0.7 - Point Cloud Data\nVERSION 0.7\n", "x"), CloudFormat::Pcd);
    EXPECT_EQ(sniffCloudFormat("VERSION .7\nFIELDS x y z\n", "x"), CloudFormat::Pcd);
    EXPECT_THROW(sniffCloudFormat("\x89PNG\r\n", "x.png"), InputError);
    EXPECT_THROW(sniffCloudFormat("", "empty"), InputError);
}

TEST(PointCloudFile, AnOrganisedAsciiPcdKeepsItsPixels) {
    TempFolder folder;
    std::string text = pcdHeader("ascii");
    char line[128];
    for (const RawPoint& p : kOrganised) {
        std::snprintf(line, sizeof line, "%g %g %g %.9g\n", p.x, p.y, p.z, packedRgb(p.r, p.g, p.b));
        text += line;
    }
    write(folder / "org.pcd", text);
    expectTheOrganisedCloud(readScene(folder / "org.pcd"));
}

TEST(PointCloudFile, AnOrganisedBinaryPcdKeepsItsPixels) {
    TempFolder folder;
    write(folder / "org.pcd", pcdHeader("binary") + binaryBody(kOrganised));
    expectTheOrganisedCloud(readScene(folder / "org.pcd"));
}

// binary_compressed, as PCL writes it: the fields one after another (all x, all y, ...), LZF-packed.
std::string compressedBody(const std::vector<RawPoint>& points, bool lie_about_size = false) {
    std::string fieldwise;
    for (int f = 0; f < 4; ++f)
        for (const RawPoint& p : points) {
            const float v = f == 0 ? p.x : f == 1 ? p.y : f == 2 ? p.z : packedRgb(p.r, p.g, p.b);
            fieldwise.append(reinterpret_cast<const char*>(&v), 4);
        }
    std::string packed(fieldwise.size() * 2 + 16, '\0');
    const unsigned int size = lzf_compress(fieldwise.data(), fieldwise.size(), packed.data(), packed.size());
    std::uint32_t sizes[2] = {size + (lie_about_size ? 1000u : 0u), static_cast<std::uint32_t>(fieldwise.size())};
    return std::string(reinterpret_cast<const char*>(sizes), 8) + packed.substr(0, size);
}

TEST(PointCloudFile, ABinaryCompressedPcdKeepsItsPixels) {
    TempFolder folder;
    write(folder / "org.pcd", pcdHeader("binary_compressed") + compressedBody(kOrganised));
    expectTheOrganisedCloud(readScene(folder / "org.pcd"));
}

TEST(PointCloudFile, MalformedPcdFilesEachGetTheirError) {
    TempFolder folder;
    const std::string body = binaryBody(kOrganised);
    EXPECT_EQ(readError(folder, pcdHeader("binary", 3, 2, "F F F F", "9") + body),
              ": POINTS 9 is not WIDTH x HEIGHT = 6");
    EXPECT_EQ(readError(folder, pcdHeader("binary") + body.substr(0, 50)),
              ": truncated: 6 points need 96 bytes of binary data, the file has 50");
    EXPECT_EQ(readError(folder, pcdHeader("binary", 3, 2, "F F F Q") + body), ": line 5: unknown field TYPE 'Q' (F, U or I)");
    EXPECT_EQ(readError(folder, pcdHeader("binary", 3, 2, "F F F") + body),
              ": 4 FIELDS but 4 SIZE, 3 TYPE and 4 COUNT entries");
    const std::string packed = compressedBody(kOrganised);
    const std::uint32_t real = static_cast<std::uint32_t>(packed.size() - 8);
    EXPECT_EQ(readError(folder, pcdHeader("binary_compressed") + compressedBody(kOrganised, true)),
              ": the compressed block says " + std::to_string(real + 1000) + " bytes, the file has " +
                  std::to_string(real) + " after it");
    EXPECT_EQ(readError(folder, pcdHeader("binary_compressed") + "\x01\x00"), ": truncated: no compressed block after DATA binary_compressed");
    EXPECT_EQ(readError(folder, pcdHeader("ascii") + "1 2 3 4\n5 6 7\n"), ": line 13: a point needs 4 values, this line has 3");
    EXPECT_EQ(readError(folder, pcdHeader("ascii") + "1 2 3 4\n"), ": truncated: POINTS says 6, the data has 1 lines");
    EXPECT_EQ(readError(folder, pcdHeader("lzma") + body), ": line 11: unknown DATA 'lzma' (ascii, binary or binary_compressed)");
    std::string no_z = pcdHeader("binary");
    no_z.replace(no_z.find("FIELDS x y z rgb"), 16, "FIELDS x y w rgb");
    EXPECT_EQ(readError(folder, no_z + body), ": no field z (a cloud needs x y z)");
    EXPECT_EQ(readError(folder, "VERSION 0.7\nFIELDS x y z\n"), ": the header has no DATA line");
}

// Open3D reads the header again, its own way, and allocates the points it counts: a header it would
// count otherwise than landsite is refused before it gets there (the fuzzer's finds: no HEIGHT and
// no POINTS, where Open3D's count was whatever its memory held).
TEST(PointCloudFile, APcdHeaderOpen3dWouldCountOtherwiseIsRefused) {
    TempFolder folder;
    const std::string body = binaryBody(kOrganised);
    const std::string fields = "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n";
    EXPECT_EQ(readError(folder, fields + "WIDTH 6\nDATA binary\n" + body),
              ": the header gives no point count (a POINTS line, or HEIGHT after WIDTH)");
    EXPECT_EQ(readError(folder, fields + "HEIGHT 1\nWIDTH 6\nDATA binary\n" + body),
              ": the header gives no point count (a POINTS line, or HEIGHT after WIDTH)");
    EXPECT_EQ(readError(folder, fields + "WIDTH 6\nHEIGHT 1\nWIDTH 2\nDATA binary\n" + body), ": line 8: a second WIDTH line");
    EXPECT_EQ(readError(folder, fields + "FIELDS x y z\nWIDTH 6\nHEIGHT 1\nDATA binary\n" + body),
              ": line 6: a second FIELDS line");
    EXPECT_EQ(readError(folder, "# " + std::string(1021, 'c') + "\n" + fields + "WIDTH 6\nPOINTS 6\nDATA binary\n" + body),
              ": line 1: a header line longer than 1022 bytes");
    // Each way of stating the count that Open3D reads as landsite does is taken (an unorganised
    // cloud: its NaN points are left out).
    const auto finite = std::count_if(kOrganised.begin(), kOrganised.end(), [](const RawPoint& p) { return std::isfinite(p.z); });
    ASSERT_LT(finite, 6);
    for (const char* count : {"WIDTH 6\nHEIGHT 1\n", "WIDTH 6\nPOINTS 6\n", "HEIGHT 1\nWIDTH 6\nPOINTS 6\n"}) {
        write(folder / "c.pcd", fields + count + "DATA binary\n" + body);
        EXPECT_EQ(static_cast<long>(readScene(folder / "c.pcd").points.size()), finite) << count;
    }
}

std::string plyHeader(const std::string& format, int vertices, const std::string& extra = "") {
    return "ply\nformat " + format + " 1.0\n" + extra + "element vertex " + std::to_string(vertices) +
           "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
           "property uchar blue\nend_header\n";
}

TEST(PointCloudFile, MalformedPlyFilesEachGetTheirError) {
    TempFolder folder;
    EXPECT_EQ(readError(folder, plyHeader("binary_little_endian", 2) + std::string(17, '\0')),
              ": truncated: 2 vertices need 30 bytes, the file has 17");
    EXPECT_EQ(readError(folder, plyHeader("binary_middle_endian", 2)), ": line 2: unknown format 'binary_middle_endian'");
    std::string bad_type = plyHeader("ascii", 1);
    bad_type.replace(bad_type.find("property uchar red"), 18, "property quad red");
    EXPECT_EQ(readError(folder, bad_type + "1 2 3 4 5 6\n"), ": line 7: unknown property type 'quad'");
    EXPECT_EQ(readError(folder, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n"),
              ": the vertex element has no property y");
    EXPECT_EQ(readError(folder, plyHeader("ascii", 4, "comment landsite organised 3 2\n")),
              ": organised 3x2 but 4 vertices");
    EXPECT_EQ(readError(folder, "ply\nformat ascii 1.0\nelement vertex 1\n"), ": the header has no end_header line");
    // An ascii body that RPly cannot parse: Open3D's reason, one line, nothing of RPly's own on stderr.
    const std::string message = readError(folder, plyHeader("ascii", 2) + "1 2 3 4 5 6\nseven\n");
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find("Read PLY failed"), std::string::npos) << message;
}

// A scene like the thesis's: points on some pixels, with their disparities (one z * d).
Scene stereoLikeScene() {
    Scene s;
    s.timestamp = 1239650120;
    s.image = Image(40, 30);
    std::mt19937 random(5);
    for (std::size_t k = 0; k < s.image.rgb.size(); ++k) s.image.rgb[k] = static_cast<std::uint16_t>(random() % 256);
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 40; ++j) {
            if ((i * 40 + j) % 7 == 3) continue;  // no point here
            Point p;
            p.i = i;
            p.j = j;
            p.d = 3000 + 10 * i;
            p.z = static_cast<float>(7500.0 / p.d);
            p.x = static_cast<float>((j - 20) * p.z / 400.0);
            p.y = static_cast<float>((i - 15) * p.z / 400.0);
            const std::size_t at = 3 * (static_cast<std::size_t>(i) * 40 + j);
            p.r = s.image.rgb[at];
            p.g = s.image.rgb[at + 1];
            p.b = s.image.rgb[at + 2];
            s.points.push_back(p);
        }
    return s;
}

void expectSameScene(const Scene& a, const Scene& b) {
    EXPECT_EQ(a.timestamp, b.timestamp);
    ASSERT_EQ(a.width(), b.width());
    ASSERT_EQ(a.height(), b.height());
    EXPECT_EQ(a.image.rgb, b.image.rgb);
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t k = 0; k < a.points.size(); ++k) {
        const Point &p = a.points[k], &q = b.points[k];
        EXPECT_EQ(p.x, q.x);
        EXPECT_EQ(p.y, q.y);
        EXPECT_EQ(p.z, q.z);
        EXPECT_EQ(p.r, q.r);
        EXPECT_EQ(p.g, q.g);
        EXPECT_EQ(p.b, q.b);
        EXPECT_EQ(p.i, q.i);
        EXPECT_EQ(p.j, q.j);
        EXPECT_EQ(p.d, q.d) << k;
        if (::testing::Test::HasFailure()) return;
    }
}

TEST(PointCloudFile, PcdAndPlyRoundTripEveryPointColourPixelAndDisparity) {
    TempFolder folder;
    const Scene scene = stereoLikeScene();
    write(folder / "s.pcd", formatPcd(scene));
    write(folder / "s.ply", formatPly(scene));
    expectSameScene(scene, readScene(folder / "s.pcd"));
    expectSameScene(scene, readScene(folder / "s.ply"));
    write(folder / "s.ppm", formatDataSet(readScene(folder / "s.pcd")));
    expectSameScene(scene, readScene(folder / "s.ppm"));
}

TEST(PointCloudFile, TwoPointsOnOnePixelCannotBeOrganised) {
    Scene scene = stereoLikeScene();
    scene.points.push_back(scene.points.front());
    try {
        (void)formatPcd(scene);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write PCD: two points on pixel (0, 0); an organised cloud holds one a pixel");
    }
}

// An unorganised cloud (a scanner's, a photogrammetry mesh's vertices) is seen straight down the
// vertical: a 2 m x 1 m patch of points 1 cm apart becomes a 202 x 101 image (about one point a
// pixel), each point on the pixel above it, x along the image's columns.
TEST(PointCloudFile, AnUnorganisedCloudIsSeenStraightDownTheVertical) {
    DecodedCloud cloud;
    for (int a = 0; a <= 200; ++a)
        for (int b = 0; b <= 100; ++b) {
            cloud.xyz.insert(cloud.xyz.end(), {a * 0.01f, b * 0.01f, 3.0f});
            cloud.rgb.insert(cloud.rgb.end(), {static_cast<std::uint8_t>(a), 7, 9});
        }
    cloud.xyz.insert(cloud.xyz.end(), {kNan, 0.f, 1.f});  // dropped
    cloud.rgb.insert(cloud.rgb.end(), {0, 0, 0});
    const Scene s = sceneFromCloud(cloud, 0, 1, 42);
    EXPECT_EQ(s.timestamp, 42);
    EXPECT_NEAR(s.width(), 201, 1);
    EXPECT_NEAR(s.height(), 101, 1);
    ASSERT_EQ(s.points.size(), 201u * 101u);
    const Point& far_corner = s.points[200 * 101 + 100];
    EXPECT_EQ(far_corner.j, s.width() - 1);
    EXPECT_EQ(far_corner.i, s.height() - 1);
    EXPECT_EQ(s.points[0].i, 0);
    EXPECT_EQ(s.points[0].j, 0);
    const Point& middle = s.points[100 * 101 + 50];
    EXPECT_NEAR(middle.j, s.width() / 2.0, 1.5);
    EXPECT_NEAR(middle.i, s.height() / 2.0, 1.5);
    EXPECT_EQ(s.image.rgb[3 * (static_cast<std::size_t>(far_corner.i) * s.width() + far_corner.j)], 200);
    // A dense cloud is held to 640 pixels on the long side.
    DecodedCloud dense;
    for (int a = 0; a <= 1000; ++a)
        for (int b = 0; b <= 10; ++b) dense.xyz.insert(dense.xyz.end(), {a * 0.001f, b * 0.0001f, 3.0f});
    EXPECT_EQ(sceneFromCloud(dense, 0, 1, 0).width(), 640);

    // A sparse cloud gets a coarser pixel: 11 x 6 points 10 cm apart over 1 m x 0.5 m, about one a pixel.
    DecodedCloud sparse;
    for (int a = 0; a <= 10; ++a)
        for (int b = 0; b <= 5; ++b) sparse.xyz.insert(sparse.xyz.end(), {a * 0.1f, b * 0.1f, 3.0f});
    const Scene coarse = sceneFromCloud(sparse, 0, 1, 0);
    EXPECT_NEAR(coarse.width() * coarse.height(), 66, 25);
    EXPECT_EQ(coarse.points.size(), 66u);
}

}  // namespace
}  // namespace landsite
