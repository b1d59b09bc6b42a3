// How long opening and saving a data set takes at the thesis's sizes (Tables 2 and 3: 68,110 to
// 214,971 points, 4.4 to 11.6 MB, 1.1 to 3.2 s to open on the thesis's machine). The goal is under
// 50 ms to open the 214,971-point file.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include <cstring>
#include <fstream>

#include <liblzf/lzf.h>

#include "landsite/io/DataSet.h"
#include "landsite/io/PointCloudFile.h"

namespace {

// A float as the thesis's ostream printed it: six significant digits, e.g. 2.44123.
float sixDigits(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return std::strtof(text, nullptr);
}

// A cloud like the Bumblebee's: ground sloping away from 1.5 m at the bottom of a 640 x 480 image
// to 5 m at the top, `count` of the pixels valid (chosen evenly at random, in scan order as
// Triclops gives them), disparities in Triclops' 1/256 pixel units, colours from the image.
landsite::Scene thesisLikeScene(std::size_t count, int kWidth = 640, int kHeight = 480) {
    constexpr double kFocalPixels = 400.0, kBaselineMetres = 0.12;
    std::mt19937 random(static_cast<unsigned>(count));
    std::normal_distribution<double> noise(0.0, 0.01);
    std::uniform_int_distribution<int> texture(0, 40);

    landsite::Scene scene;
    scene.timestamp = 1239650120;
    scene.image = landsite::Image(kWidth, kHeight);
    for (int i = 0; i < kHeight; ++i) {
        for (int j = 0; j < kWidth; ++j) {
            const std::size_t s = scene.image.sampleIndex(i, j);
            scene.image.rgb[s] = static_cast<std::uint16_t>(90 + i / 8 + texture(random));
            scene.image.rgb[s + 1] = static_cast<std::uint16_t>(110 + j / 10 + texture(random));
            scene.image.rgb[s + 2] = static_cast<std::uint16_t>(60 + texture(random));
        }
    }
    scene.points.reserve(count);
    std::size_t needed = count;
    std::size_t left = static_cast<std::size_t>(kWidth) * kHeight;
    for (int i = 0; i < kHeight; ++i) {
        for (int j = 0; j < kWidth; ++j, --left) {
            // Selection sampling: exactly `count` pixels, each equally likely.
            if (std::uniform_int_distribution<std::size_t>(0, left - 1)(random) >= needed) continue;
            --needed;
            const double z = 1.5 + 3.5 * (1.0 - static_cast<double>(i) / kHeight) + noise(random);
            const double disparityPixels = kFocalPixels * kBaselineMetres / z;
            landsite::Point p;
            p.x = sixDigits((j - kWidth / 2.0) * z / kFocalPixels);
            p.y = sixDigits((i - kHeight / 2.0) * z / kFocalPixels);
            p.z = sixDigits(z);
            const std::size_t s = scene.image.sampleIndex(i, j);
            p.r = scene.image.rgb[s];
            p.g = scene.image.rgb[s + 1];
            p.b = scene.image.rgb[s + 2];
            p.i = i;
            p.j = j;
            p.d = static_cast<std::int32_t>(std::lround(disparityPixels * 256.0));
            scene.points.push_back(p);
        }
    }
    return scene;
}

// A folder of its own under the temporary directory, gone when the benchmark ends.
class BenchFolder {
public:
    BenchFolder()
        : path_(std::filesystem::temp_directory_path() /
                ("landsite-bench-io-" + std::to_string(::getpid()))) {
        std::filesystem::create_directories(path_);
    }
    ~BenchFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

void reportSize(benchmark::State& state, std::size_t points, std::size_t bytes) {
    state.counters["points"] = static_cast<double>(points);
    state.counters["file_bytes"] = static_cast<double>(bytes);
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}

void BM_ReadDataSet(benchmark::State& state) {
    BenchFolder folder;
    const landsite::Scene scene = thesisLikeScene(static_cast<std::size_t>(state.range(0)));
    const auto path = folder.path() / "scene.ppm";
    landsite::writeDataSet(scene, path);
    for (auto _ : state) {
        landsite::Scene back = landsite::readDataSet(path);
        benchmark::DoNotOptimize(back.points.data());
        if (back.points.size() != scene.points.size()) state.SkipWithError("point count differs");
    }
    reportSize(state, scene.points.size(), std::filesystem::file_size(path));
}

void BM_ParseDataSet(benchmark::State& state) {
    const landsite::Scene scene = thesisLikeScene(static_cast<std::size_t>(state.range(0)));
    const std::string bytes = landsite::formatDataSet(scene);
    for (auto _ : state) {
        landsite::Scene back = landsite::parseDataSet(bytes.data(), bytes.size(), "memory");
        benchmark::DoNotOptimize(back.points.data());
    }
    reportSize(state, scene.points.size(), bytes.size());
}

void BM_FormatDataSet(benchmark::State& state) {
    const landsite::Scene scene = thesisLikeScene(static_cast<std::size_t>(state.range(0)));
    std::size_t size = 0;
    for (auto _ : state) {
        const std::string bytes = landsite::formatDataSet(scene);
        size = bytes.size();
        benchmark::DoNotOptimize(bytes.data());
    }
    reportSize(state, scene.points.size(), size);
}

// Includes the fsync of the file and its folder that writeDataSet does before and after renaming.
void BM_WriteDataSet(benchmark::State& state) {
    BenchFolder folder;
    const landsite::Scene scene = thesisLikeScene(static_cast<std::size_t>(state.range(0)));
    const auto path = folder.path() / "scene.ppm";
    for (auto _ : state) {
        landsite::writeDataSet(scene, path, landsite::WriteOptions{.overwrite = true});
    }
    reportSize(state, scene.points.size(), std::filesystem::file_size(path));
}

// The point counts of the thesis's Tables 2 and 3.
void thesisSizes(benchmark::internal::Benchmark* benchmark) {
    for (const int points : {68110, 95994, 120612, 214971}) benchmark->Arg(points);
    benchmark->Unit(benchmark::kMillisecond);
}

// PCD and PLY through readScene (header checks, then Open3D in its module), beside the thesis's
// reader on the same points (issue 12): a full 640 x 480 organised cloud as binary_compressed PCD,
// as PCL writes Kinect and stereo clouds, and a million-point binary PLY.
std::string compressedPcd(const landsite::Scene& scene) {
    const std::string binary = landsite::formatPcd(scene);
    const std::size_t header_end = binary.find("DATA binary\n") + 12;
    std::string header = binary.substr(0, header_end);
    header.replace(header.find("DATA binary"), 11, "DATA binary_compressed");
    const std::string body = binary.substr(header_end);
    constexpr std::size_t kFields = 5, kPointBytes = 20;
    const std::size_t n = body.size() / kPointBytes;
    std::string fieldwise(body.size(), '\0');
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t f = 0; f < kFields; ++f) std::memcpy(&fieldwise[(f * n + k) * 4], &body[k * kPointBytes + f * 4], 4);
    std::string packed(fieldwise.size() + fieldwise.size() / 16 + 64, '\0');
    const unsigned size = lzf_compress(fieldwise.data(), fieldwise.size(), packed.data(), packed.size());
    const std::uint32_t sizes[2] = {size, static_cast<std::uint32_t>(fieldwise.size())};
    return header + std::string(reinterpret_cast<const char*>(sizes), 8) + packed.substr(0, size);
}

enum class FileKind { DataSet, CompressedPcd, BinaryPly };

void BM_ReadScene(benchmark::State& state, FileKind kind) {
    BenchFolder folder;
    const std::size_t points = static_cast<std::size_t>(state.range(0));
    const int side_w = points > 307200 ? 1000 : 640, side_h = points > 307200 ? 1000 : 480;
    const landsite::Scene scene = thesisLikeScene(points, side_w, side_h);
    const auto path = folder.path() / "scene";
    {
        std::ofstream out(path, std::ios::binary);
        out << (kind == FileKind::DataSet         ? landsite::formatDataSet(scene)
                : kind == FileKind::CompressedPcd ? compressedPcd(scene)
                                                  : landsite::formatPly(scene));
    }
    for (auto _ : state) {
        landsite::Scene back = landsite::readScene(path);
        benchmark::DoNotOptimize(back.points.data());
        if (back.points.size() != scene.points.size()) state.SkipWithError("point count differs");
    }
    reportSize(state, scene.points.size(), std::filesystem::file_size(path));
}

BENCHMARK_CAPTURE(BM_ReadScene, thesis_data_set, FileKind::DataSet)->Arg(307200)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadScene, pcd_binary_compressed, FileKind::CompressedPcd)->Arg(307200)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadScene, ply_binary, FileKind::BinaryPly)->Arg(1000000)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_ReadDataSet)->Apply(thesisSizes);
BENCHMARK(BM_ParseDataSet)->Apply(thesisSizes);
BENCHMARK(BM_FormatDataSet)->Apply(thesisSizes);
BENCHMARK(BM_WriteDataSet)->Apply(thesisSizes);

}  // namespace
