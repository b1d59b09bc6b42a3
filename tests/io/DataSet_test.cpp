#include "landsite/io/DataSet.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "common/TempFolder.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

using namespace std::string_literals;
using test::TempFolder;

// Bit-for-bit equality: -0 differs from 0 and every float must come back with the same bits.
void expectSameScene(const Scene& expected, const Scene& actual) {
    EXPECT_EQ(expected.timestamp, actual.timestamp);
    EXPECT_EQ(expected.image.width, actual.image.width);
    EXPECT_EQ(expected.image.height, actual.image.height);
    EXPECT_EQ(expected.image.maxval, actual.image.maxval);
    EXPECT_TRUE(expected.image.rgb == actual.image.rgb);
    ASSERT_EQ(expected.points.size(), actual.points.size());
    for (std::size_t k = 0; k < expected.points.size(); ++k) {
        const Point& a = expected.points[k];
        const Point& b = actual.points[k];
        const float fa[] = {a.x, a.y, a.z, a.r, a.g, a.b};
        const float fb[] = {b.x, b.y, b.z, b.r, b.g, b.b};
        for (int f = 0; f < 6; ++f) {
            ASSERT_EQ(std::bit_cast<std::uint32_t>(fa[f]), std::bit_cast<std::uint32_t>(fb[f]))
                << "point " << k << " field " << f << ": " << fa[f] << " vs " << fb[f];
        }
        ASSERT_EQ(a.i, b.i) << "point " << k;
        ASSERT_EQ(a.j, b.j) << "point " << k;
        ASSERT_EQ(a.d, b.d) << "point " << k;
    }
}

float anyFiniteFloat(std::mt19937& random) {
    std::uniform_int_distribution<std::uint32_t> bits;
    for (;;) {
        const float value = std::bit_cast<float>(bits(random));
        if (std::isfinite(value)) return value;
    }
}

// Half the values are arbitrary bit patterns (denormals, 1e38, -0 ...), half look like a stereo
// cloud: metres with a few decimals and integral colours.
Scene randomScene(unsigned seed, int width, int height, int maxval, std::size_t count) {
    std::mt19937 random(seed);
    Scene scene;
    scene.timestamp = std::uniform_int_distribution<std::int64_t>(
        std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max())(random);
    scene.image = Image(width, height, maxval);
    std::uniform_int_distribution<int> sample(0, maxval);
    for (auto& s : scene.image.rgb) s = static_cast<std::uint16_t>(sample(random));
    std::uniform_int_distribution<int> row(0, height - 1), col(0, width - 1), colour(0, 255);
    std::uniform_int_distribution<std::int32_t> disparity(std::numeric_limits<std::int32_t>::min(),
                                                          std::numeric_limits<std::int32_t>::max());
    std::uniform_real_distribution<float> metres(-5.0f, 5.0f);
    for (std::size_t k = 0; k < count; ++k) {
        Point p;
        if (k % 2 == 0) {
            p.x = anyFiniteFloat(random);
            p.y = anyFiniteFloat(random);
            p.z = anyFiniteFloat(random);
            p.r = anyFiniteFloat(random);
            p.g = anyFiniteFloat(random);
            p.b = anyFiniteFloat(random);
            p.d = disparity(random);
        } else {
            p.x = std::round(metres(random) * 1e5f) / 1e5f;
            p.y = metres(random);
            p.z = std::abs(metres(random));
            p.r = static_cast<float>(colour(random));
            p.g = static_cast<float>(colour(random));
            p.b = static_cast<float>(colour(random));
            p.d = std::uniform_int_distribution<std::int32_t>(0, 0xff00)(random);
        }
        p.i = row(random);
        p.j = col(random);
        scene.points.push_back(p);
    }
    return scene;
}

Scene parse(const std::string& bytes, const std::string& name = "test.ppm") {
    return parseDataSet(bytes.data(), bytes.size(), name);
}

// The error parseDataSet gives for `bytes`, or "" if it gives none.
std::string parseError(const std::string& bytes) {
    try {
        parse(bytes, "bad.ppm");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

void writeFile(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::string kPixels2x2 = "\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\xff"s;

TEST(FormatDataSet, WritesWhatCloudSaveWrites) {
    Scene scene;
    scene.timestamp = 1239650120;
    scene.image = Image(2, 2);
    for (std::size_t k = 0; k < 12; ++k)
        scene.image.rgb[k] = static_cast<std::uint8_t>(kPixels2x2[k]);
    scene.points.push_back({2.44123f, -0.534123f, 3.0f, 128.0f, 64.0f, 0.0f, 1, 0, 4660});
    scene.points.push_back({0.1f, 1e-5f, -0.0f, 255.0f, 1.5f, 7.0f, 0, 1, -3});
    EXPECT_EQ(formatDataSet(scene),
              "P6\n#time=1239650120\n#pointcount=2\n"
              "#2.44123 -0.534123 3 128 64 0 1 0 4660\n"
              "#0.1 1e-05 -0 255 1.5 7 0 1 -3\n"
              "2 2\n255\n" +
                  kPixels2x2);
}

TEST(FormatDataSet, WritesSixteenBitSamplesMostSignificantByteFirst) {
    Scene scene;
    scene.image = Image(1, 1, 4095);
    scene.image.rgb = {0x0102, 0x0fff, 0};
    EXPECT_EQ(formatDataSet(scene),
              "P6\n#time=0\n#pointcount=0\n1 1\n4095\n\x01\x02\x0f\xff\x00\x00"s);
}

TEST(FormatDataSet, KeepsEveryDigitAFloatNeeds) {
    Scene scene;
    scene.image = Image(1, 1);
    const float justAbove = std::nextafter(2.44123f, 3.0f);  // 2.44123 alone would lose this float
    scene.points.push_back({justAbove, 16777216.0f, 1e-45f, 0, 0, 0, 0, 0, 0});
    const std::string text = formatDataSet(scene);
    EXPECT_NE(text.find("#2.4412303 16777216 1e-45 0 0 0 0 0 0\n"), std::string::npos) << text;
    expectSameScene(scene, parse(text));
}

TEST(FormatDataSet, RefusesWhatTheReaderWouldReject) {
    Scene good;
    good.image = Image(4, 3);
    good.points.push_back({1, 2, 3, 4, 5, 6, 2, 3, 7});
    EXPECT_NO_THROW(formatDataSet(good));

    auto expectRefused = [](const Scene& scene, const std::string& problem) {
        try {
            formatDataSet(scene);
            ADD_FAILURE() << "no error for " << problem;
        } catch (const InputError& error) {
            EXPECT_NE(std::string(error.what()).find(problem), std::string::npos) << error.what();
        }
    };
    Scene nan = good;
    nan.points[0].y = std::numeric_limits<float>::quiet_NaN();
    expectRefused(nan, "point 0 has a value that is not finite");
    Scene infinite = good;
    infinite.points[0].b = -std::numeric_limits<float>::infinity();
    expectRefused(infinite, "not finite");
    Scene outside = good;
    outside.points[0].i = 3;
    expectRefused(outside, "pixel (row 3, column 3) is outside the image");
    Scene empty = good;
    empty.image = Image();
    expectRefused(empty, "the image is empty (0 x 0)");
    Scene wrongSize = good;
    wrongSize.image.rgb.pop_back();
    expectRefused(wrongSize, "the image has 35 samples");
    Scene tooBright = good;
    tooBright.image.maxval = 100;
    tooBright.image.rgb[5] = 101;
    expectRefused(tooBright, "image sample 5 is 101, larger than maxval 100");
    Scene noMaxval = good;
    noMaxval.image.maxval = 0;
    expectRefused(noMaxval, "maxval 0 is outside 1..65535");
}

TEST(DataSetRoundTrip, RandomEightBitScenesComeBackBitForBit) {
    for (unsigned seed = 1; seed <= 8; ++seed) {
        const Scene scene = randomScene(seed, 1 + seed * 7, 1 + seed * 5, 255, 200 * seed);
        const std::string text = formatDataSet(scene);
        const Scene back = parse(text);
        expectSameScene(scene, back);
        EXPECT_EQ(formatDataSet(back), text) << "seed " << seed;
    }
}

TEST(DataSetRoundTrip, RandomSixteenBitScenesComeBackBitForBit) {
    for (unsigned seed = 1; seed <= 8; ++seed) {
        const int maxval = seed % 2 ? 65535 : 256 + static_cast<int>(seed) * 1000;
        const Scene scene = randomScene(100 + seed, 3 + seed * 3, 2 + seed * 4, maxval, 150 * seed);
        const std::string text = formatDataSet(scene);
        const Scene back = parse(text);
        EXPECT_EQ(back.image.maxval, maxval);
        expectSameScene(scene, back);
        EXPECT_EQ(formatDataSet(back), text) << "seed " << seed;
    }
}

TEST(DataSetRoundTrip, SmallMaxvalKeepsOneBytePerSample) {
    const Scene scene = randomScene(7, 5, 4, 15, 30);
    const std::string text = formatDataSet(scene);
    ASSERT_GT(text.size(), 67u);
    EXPECT_EQ(text.substr(text.size() - 60 - 7, 7), "5 4\n15\n");  // then 60 one-byte samples
    expectSameScene(scene, parse(text));
}

TEST(DataSetRoundTrip, WriteThenReadAThesisSizedFile) {
    TempFolder folder;
    const Scene scene = randomScene(42, 640, 480, 255, 5000);
    const auto path = folder / "1239650120.ppm";
    writeDataSet(scene, path);
    expectSameScene(scene, readDataSet(path));
    EXPECT_EQ(folder.names(), std::vector<std::string>{"1239650120.ppm"});
}

TEST(ParseDataSet, BothHeaderSpellingsGiveTheSameScene) {
    const std::string pixels = "\n2 2\n255\n" + kPixels2x2;
    const std::string written =
        "P6\n#time=123\n#pointcount=2\n#0.1 0.2 2.5 10 20 30 1 0 900\n#-1 -2 -3 0 0 0 0 1 901" +
        pixels;
    const std::string documented =
        "P6\n# time = 123\n# point count = 2\n# 0.1 0.2 2.5 10 20 30 1 0 900\n"
        "#  -1\t-2 -3 0 0 0 0 1 901  " +
        pixels;
    const std::string openCode =
        "P6\n#time= 123\n#pointcount= 2\n# 0.1 0.2 2.5 10 20 30 1 0 900\n# -1 -2 -3 0 0 0 0 1 901" +
        pixels;
    const Scene scene = parse(written);
    EXPECT_EQ(scene.timestamp, 123);
    ASSERT_EQ(scene.points.size(), 2u);
    EXPECT_EQ(scene.points[0].x, 0.1f);
    EXPECT_EQ(scene.points[0].z, 2.5f);
    EXPECT_EQ(scene.points[0].i, 1);
    EXPECT_EQ(scene.points[0].j, 0);
    EXPECT_EQ(scene.points[0].d, 900);
    EXPECT_EQ(scene.points[1].z, -3.0f);
    EXPECT_EQ(scene.points[1].j, 1);
    EXPECT_EQ(scene.image.rgb[11], 255);
    expectSameScene(scene, parse(documented));
    expectSameScene(scene, parse(openCode));
}

TEST(ParseDataSet, AcceptsCrlfLineEnds) {
    const Scene scene = randomScene(3, 6, 5, 255, 40);
    const std::string lf = formatDataSet(scene);
    const std::size_t pixelsStart = lf.size() - scene.image.rgb.size();
    std::string crlf;
    for (std::size_t k = 0; k < pixelsStart; ++k) {
        if (lf[k] == '\n') crlf += '\r';
        crlf += lf[k];
    }
    crlf += lf.substr(pixelsStart);
    ASSERT_EQ(crlf.size(), lf.size() + 45);  // 3 + 40 point lines + size + maxval
    expectSameScene(scene, parse(crlf));
}

TEST(ParseDataSet, PixelDataMayStartWithANewline) {
    // With LF after maxval, a first sample of 13 10 ("\r\n") must stay pixel data.
    const std::string text = "P6\n#time=1\n#pointcount=0\n1 2\n255\n\r\n\x01\x02\x03\x04"s;
    const Scene scene = parse(text);
    EXPECT_EQ(scene.image.rgb, (std::vector<std::uint16_t>{13, 10, 1, 2, 3, 4}));
}

TEST(ParseDataSet, ReadsSixteenBitSamplesMostSignificantByteFirst) {
    const std::string text = "P6\n#time=1\n#pointcount=0\n1 1\n1000\n\x01\x02\x03\xe8\x00\x07"s;
    const Scene scene = parse(text);
    EXPECT_EQ(scene.image.maxval, 1000);
    EXPECT_EQ(scene.image.rgb, (std::vector<std::uint16_t>{0x0102, 1000, 7}));
}

TEST(ParseDataSet, TakesHeaderFieldsOnOneLineAsNetpbmAllows) {
    const Scene scene = parse("P6\n#time=1\n#pointcount=0\n2 2 255\n" + kPixels2x2);
    EXPECT_EQ(scene.image.width, 2);
    EXPECT_EQ(scene.image.maxval, 255);
}

// A valid header and point part for a 2 x 2 image, for the bad-input cases to spoil one piece of.
std::string dataSet(const std::string& points, int count,
                    const std::string& tail = "2 2\n255\n" + kPixels2x2) {
    return "P6\n#time=1239650120\n#pointcount=" + std::to_string(count) + "\n" + points + tail;
}
const std::string kLine = "#0.123456 -0.654321 2.44123 128 128 128 1 1 4660\n";

struct BadInput {
    const char* label;
    std::string bytes;
    const char* problem;  // what the message must say
};

void PrintTo(const BadInput& input, std::ostream* out) { *out << input.label; }

class ParseDataSetRejects : public testing::TestWithParam<BadInput> {};

TEST_P(ParseDataSetRejects, WithAOneLineMessageNamingFileAndProblem) {
    ASSERT_EQ(parseError(dataSet(kLine + kLine, 2)), "") << "the unspoilt data set must parse";
    const std::string message = parseError(GetParam().bytes);
    ASSERT_NE(message, "") << "no InputError";
    EXPECT_EQ(message.rfind("bad.ppm: ", 0), 0u) << message;
    EXPECT_NE(message.find(GetParam().problem), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

const std::vector<BadInput> kBadInputs = {
    {"EmptyFile", "", "bad.ppm: empty file"},
    {"NotPpm", "GIF89a\x01\x02", "not a P6 data set: it starts with 'GIF89a\\x01\\x02'"},
    {"GreyPgm", "P5\n2 2\n255\n\x01\x02\x03\x04"s, "not a P6 data set"},
    {"PlainPpm", "P3\n2 2\n255\n1 2 3\n", "a plain (ASCII) PPM, P3"},
    {"MagicNotAlone", "P6 2 2 255\n", "line 1: expected 'P6' alone on the first line"},
    {"OnlyMagic", "P6\n",
     "truncated header: the file ends after line 1, expected '#time=<seconds>'"},
    {"MagicWithoutNewline", "P6", "line 1: truncated header"},
    {"TimeWithoutNewline", "P6\n#time=12", "line 2: truncated header"},
    {"NoTimeLine", "P6\n#pointcount=0\n2 2\n255\n" + kPixels2x2,
     "line 2: expected '#time=<seconds>'"},
    {"TimeNotAnInteger", "P6\n#time=12:30\n#pointcount=0\n",
     "line 2: expected an integer after '=', got '12:30'"},
    {"TimeOutOfRange", "P6\n#time=99999999999999999999\n", "line 2: expected an integer"},
    {"NoPointCount", "P6\n#time=1\n2 2\n255\n" + kPixels2x2,
     "line 3: expected '#pointcount=<number of points>'"},
    {"PointCountMisspelt", "P6\n#time=1\n#pointcont=1\n" + kLine + "2 2\n255\n" + kPixels2x2,
     "line 3: expected '#pointcount=<number of points>', got '#pointcont=1'"},
    {"NegativePointCount", dataSet("", -1), "line 3: point count -1 is negative"},
    {"HugePointCount",
     "P6\n#time=1\n# point count = 1000000000000\n" + kLine + "2 2\n255\n" + kPixels2x2,
     "line 3: point count 1000000000000 cannot be right"},
    {"FewerPointLines", dataSet(kLine, 2),
     "line 5: point count is 2 but only 1 point lines follow"},
    {"NoPointLinesAtAll", dataSet("", 2, "2 2\n255\n" + std::string(100, '\0')),
     "line 4: point count is 2 but only 0 point lines follow; this line is '2 2'"},
    {"MorePointLines", dataSet(kLine + kLine + kLine, 2),
     "line 6: point count is 2 but more point lines follow"},
    {"TruncatedInPointLines", dataSet(kLine + kLine, 3, "#0.1 0.2 0."), "line 6: truncated header"},
    {"TruncatedAfterPointLines", dataSet(kLine + kLine, 2, ""),
     "truncated header: the file ends after line 5, expected the image width"},
    {"TooFewNumbers", dataSet("#0.1 0.2 0.3 1\n" + kLine, 2),
     "line 4: expected 9 numbers in a point line, got 4"},
    {"TooManyNumbers", dataSet(kLine + "#1 2 3 4 5 6 1 1 4 5\n", 2),
     "line 5: expected 9 numbers in a point line, got 10"},
    {"EmptyPointLine", dataSet("#\n" + kLine, 2),
     "line 4: expected 9 numbers in a point line, got 0"},
    {"NanCoordinate", dataSet("#nan 1 1 1 1 1 1 1 1\n" + kLine, 2),
     "line 4: x is not a finite float (NaN, infinite or out of range): 'nan'"},
    {"InfiniteCoordinate", dataSet(kLine + "#1 1 -inf 1 1 1 1 1 1\n", 2),
     "line 5: z is not a finite float"},
    {"CoordinateOutOfFloatRange", dataSet("#1 1e39 1 1 1 1 1 1 1\n" + kLine, 2),
     "line 4: y is not a finite float"},
    {"InfiniteColour", dataSet("#1 1 1 1 1 infinity 1 1 1\n" + kLine, 2),
     "line 4: b is not a finite float"},
    {"WordForNumber", dataSet("#1 1 1 red 1 1 1 1 1\n" + kLine, 2),
     "line 4: r is not a number: 'red'"},
    {"NumberWithJunk", dataSet("#1 1 1 1 1e 1 1 1 1\n" + kLine, 2),
     "line 4: g is not a number: '1e'"},
    {"FractionalRow", dataSet("#1 1 1 1 1 1 1.5 1 1\n" + kLine, 2),
     "line 4: i (pixel row) is not an integer: '1.5'"},
    {"DisparityOutOfRange", dataSet("#1 1 1 1 1 1 1 1 99999999999\n" + kLine, 2),
     "line 4: d (disparity) is out of the 32-bit range: '99999999999'"},
    {"RowOutsideImage", dataSet(kLine + "#1 1 1 1 1 1 2 0 1\n", 2),
     "line 5: pixel (row i=2, column j=0) is outside the 2 x 2 image"},
    {"NegativeColumn", dataSet("#1 1 1 1 1 1 0 -1 1\n" + kLine, 2),
     "line 4: pixel (row i=0, column j=-1) is outside"},
    {"ZeroWidth", dataSet(kLine, 1, "0 2\n255\n"), "line 5: image size 0 x 2 is empty"},
    {"ZeroHeight", dataSet(kLine, 1, "2 0\n255\n"), "line 5: image size 2 x 0 is empty"},
    {"AbsurdWidth", dataSet(kLine, 1, "40000 2\n255\n" + std::string(100, 'x')),
     "line 5: image size 40000 x 2 is larger than the limit of 32768 pixels per side"},
    {"HugeWidth", dataSet(kLine, 1, "99999999999 2\n255\n"),
     "line 5: the image width '99999999999' is far too large"},
    {"NegativeWidth", dataSet(kLine, 1, "-2 2\n255\n"),
     "line 5: expected the image width (a positive integer), got '-2'"},
    {"SizeNotANumber", dataSet(kLine, 1, "2 two\n255\n"),
     "line 5: expected the image height (a positive integer), got 'two'"},
    {"MorePixelsThanBytes", dataSet(kLine, 1, "30000 30000\n255\n" + kPixels2x2),
     "pixel data is short: expected 2700000000 bytes (30000 x 30000 x 3 samples of 1 byte), found "
     "12"},
    {"ZeroMaxval", dataSet(kLine, 1, "2 2\n0\n" + kPixels2x2),
     "line 6: maxval 0 is outside 1..65535"},
    {"HugeMaxval", dataSet(kLine, 1, "2 2\n65536\n" + kPixels2x2 + kPixels2x2),
     "line 6: maxval 65536 is outside 1..65535"},
    {"MaxvalWithJunk", dataSet(kLine, 1, "2 2\n255x" + kPixels2x2),
     "line 6: expected the image maxval (a positive integer), got '255x"},
    {"NoPixelData", dataSet(kLine, 1, "2 2\n255"), "pixel data missing: expected 12 bytes"},
    {"ShortPixelData", dataSet(kLine, 1, "2 2\n255\n" + kPixels2x2.substr(1)),
     "pixel data is short: expected 12 bytes (2 x 2 x 3 samples of 1 byte), found 11"},
    {"ShortSixteenBitPixelData", dataSet(kLine, 1, "2 2\n65535\n" + kPixels2x2),
     "pixel data is short: expected 24 bytes (2 x 2 x 3 samples of 2 bytes), found 12"},
    {"TrailingData", dataSet(kLine, 1, "2 2\n255\n" + kPixels2x2 + "abc"),
     "3 bytes of trailing data after the pixel data"},
    {"SampleAboveMaxval", dataSet(kLine, 1, "2 2\n10\n" + kPixels2x2),
     "pixel sample 11 at row 1, column 1 is larger than maxval 10"},
    {"ControlBytesAreShownEscaped", "P6\n#time=\x01\x7f\n"s, "got '\\x01\\x7f'"},
};

INSTANTIATE_TEST_SUITE_P(BadInputs, ParseDataSetRejects, testing::ValuesIn(kBadInputs),
                         [](const testing::TestParamInfo<BadInput>& info) {
                             return info.param.label;
                         });

// The reader takes short decimals ("-1.4785559", "82") and short integers by a quick path of its
// own. Every number a point line may hold must still read as a correct parser reads it (the
// standard library's from_chars), to the bit: digits either side of the limits of the quick
// path (nine digits, ten decimals), numbers halfway between two floats, leading zeros, minus
// zero, exponents.
TEST(ParseDataSet, EveryPointNumberReadsAsFromCharsReadsIt) {
    std::mt19937 random(2024);
    auto digits = [&](int n) {
        std::string d;
        for (int k = 0; k < n; ++k) d += static_cast<char>('0' + random() % 10);
        return d;
    };
    auto decimal = [&] {
        std::string t = random() % 3 == 0 ? "-" : "";
        t += digits(1 + static_cast<int>(random() % 9));
        if (random() % 4 != 0) t += "." + digits(1 + static_cast<int>(random() % 12));
        if (random() % 10 == 0) t += "e" + std::string(random() % 2 ? "-" : "") + digits(1);
        return t;
    };
    auto integer = [&] {
        const std::int64_t v = static_cast<std::int64_t>(random() % 2000000001u) - 1000000000;
        return random() % 8 == 0 ? std::to_string(v % 1000) : std::to_string(v);
    };
    const std::vector<std::string> edges = {"0", "-0", "0.0", "-0.0", "16777216", "16777217", "1677721.7",
                                            "0.0000000001", "0.00000000001", "1.6777216", "007.50", "123456789",
                                            "1234567890", "9.999999999", "0.1", "3.4e38", "1.5e-7", "-8388608.5",
                                            "8388609.5", "33554435", "33554437", "999999999", "2.4501784",
                                            "0.000000001", "1.0000000596", "123456789.5"};
    constexpr int kPoints = 20000;
    std::string lines;
    std::vector<std::array<std::string, 9>> tokens(kPoints);
    for (int k = 0; k < kPoints; ++k) {
        for (int f = 0; f < 6; ++f)
            tokens[k][f] = k < static_cast<int>(edges.size()) && f == 0 ? edges[k] : decimal();
        // The pixel must lie in the 1 x 1 image; the disparity may be any 32-bit integer.
        static const std::string kZeros[] = {"0", "-0", "00", "000000000", "0000000000"};
        tokens[k][6] = kZeros[random() % 5];
        tokens[k][7] = kZeros[random() % 5];
        static const std::string kExtremes[] = {"-0", "0", "-2147483648", "2147483647", "999999999", "-1000000000"};
        tokens[k][8] = k < 6 ? kExtremes[k] : integer();
        lines += '#';
        for (int f = 0; f < 9; ++f) lines += (f ? " " : "") + tokens[k][f];
        lines += '\n';
    }
    Scene empty;
    empty.image = Image(1, 1, 255);
    const std::string header = formatDataSet(empty);
    const std::string count = "#pointcount=0\n";
    const std::size_t at = header.find(count);
    ASSERT_NE(at, std::string::npos) << header;
    const std::string text = header.substr(0, at) + "#pointcount=" + std::to_string(kPoints) + "\n" + lines +
                             header.substr(at + count.size());
    const Scene scene = parseDataSet(text.data(), text.size(), "numbers.ppm");
    ASSERT_EQ(scene.points.size(), static_cast<std::size_t>(kPoints));
    int mismatches = 0;
    for (int k = 0; k < kPoints && mismatches < 10; ++k) {
        const Point& p = scene.points[k];
        const float got[] = {p.x, p.y, p.z, p.r, p.g, p.b};
        for (int f = 0; f < 6; ++f) {
            float want = 0;
            const std::string& t = tokens[k][f];
            std::from_chars(t.data(), t.data() + t.size(), want);
            if (std::bit_cast<std::uint32_t>(got[f]) != std::bit_cast<std::uint32_t>(want)) {
                ADD_FAILURE() << "'" << t << "' read as " << got[f] << ", from_chars gives " << want;
                ++mismatches;
            }
        }
        const std::int32_t got_int[] = {p.i, p.j, p.d};
        for (int f = 6; f < 9; ++f) {
            std::int32_t want = 0;
            const std::string& t = tokens[k][f];
            std::from_chars(t.data(), t.data() + t.size(), want);
            if (got_int[f - 6] != want) {
                ADD_FAILURE() << "'" << t << "' read as " << got_int[f - 6];
                ++mismatches;
            }
        }
    }
}

// readDataSet reads a file through one reused buffer, sliding it along; a line, a header number
// or the pixel data may then straddle two reads. Read through buffers from one byte up, every
// file must give what parsing it whole in memory gives: the same scene to the bit, or the same
// message. The files: every bad input above, and every prefix of three good data sets (8-bit,
// 16-bit, CRLF), which stop inside each line, number and pixel in turn.
TEST(ReadDataSet, ThroughAnyBufferSizeGivesWhatParsingInMemoryGives) {
    TempFolder folder;
    const std::filesystem::path path = folder / "chunks.ppm";
    std::vector<std::string> files;
    for (const BadInput& input : kBadInputs) files.push_back(input.bytes);
    std::string crlf;
    for (const char c : formatDataSet(randomScene(7, 3, 2, 255, 4))) {
        if (c == '\n' && crlf.size() < 120) crlf += '\r';  // the header's lines, not the pixels
        crlf += c;
    }
    for (const std::string& good : {formatDataSet(randomScene(5, 3, 2, 255, 5)),
                                    formatDataSet(randomScene(6, 2, 2, 65535, 3)), crlf})
        for (std::size_t size = 0; size <= good.size(); ++size) files.push_back(good.substr(0, size));
    int scenes = 0, errors = 0;
    for (const std::string& bytes : files) {
        writeFile(path, bytes);
        std::string expected_error;
        Scene expected;
        try {
            expected = parseDataSet(bytes.data(), bytes.size(), path.string());
        } catch (const InputError& e) {
            expected_error = e.what();
        }
        (expected_error.empty() ? scenes : errors) += 1;
        for (const std::size_t chunk : {1, 2, 3, 5, 16, 64, 1 << 20}) {
            try {
                const Scene got = detail::readDataSet(path, chunk);
                ASSERT_EQ(expected_error, "") << "chunk " << chunk << ", " << bytes.size() << " bytes";
                expectSameScene(expected, got);
            } catch (const InputError& e) {
                ASSERT_EQ(e.what(), expected_error) << "chunk " << chunk << ", " << bytes.size() << " bytes";
            }
        }
    }
    EXPECT_EQ(scenes, 3) << "each good data set parses only whole";
    EXPECT_GT(errors, 300);
}

TEST(ParseDataSet, AcceptsAnEmptyCloud) {
    const Scene scene = parse(dataSet("", 0));
    EXPECT_TRUE(scene.points.empty());
    EXPECT_EQ(scene.image.width, 2);
    EXPECT_EQ(scene.timestamp, 1239650120);
}

TEST(ReadDataSet, NamesAMissingFile) {
    TempFolder folder;
    const auto path = folder / "nothing.ppm";
    try {
        readDataSet(path);
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_EQ(std::string(error.what()), path.string() + ": no such file");
    }
}

TEST(ReadDataSet, RefusesADirectory) {
    TempFolder folder;
    try {
        readDataSet(folder.path());
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_EQ(std::string(error.what()),
                  folder.path().string() + ": is a folder, not a data set file");
    }
}

TEST(ReadDataSet, RefusesAnEmptyFileAndNamesIt) {
    TempFolder folder;
    const auto path = folder / "empty.ppm";
    writeFile(path, "");
    try {
        readDataSet(path);
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_EQ(std::string(error.what()),
                  path.string() + ": empty file, expected a P6 data set");
    }
}

TEST(ReadDataSet, GivesTheLineNumberOfABadPointLine) {
    TempFolder folder;
    const auto path = folder / "scene.ppm";
    writeFile(path, dataSet(kLine + kLine + kLine + "#0.1 0.2 0.3 1\n", 4));
    try {
        readDataSet(path);
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_EQ(std::string(error.what()),
                  path.string() + ": line 7: expected 9 numbers in a point line, got 4");
    }
}

TEST(WriteDataSet, NeverOverwritesUnlessAsked) {
    TempFolder folder;
    const auto path = folder / "scene.ppm";
    const Scene first = randomScene(1, 8, 6, 255, 20);
    const Scene second = randomScene(2, 8, 6, 255, 30);
    writeDataSet(first, path);
    try {
        writeDataSet(second, path);
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_EQ(std::string(error.what()),
                  path.string() + ": already exists; not overwriting it");
    }
    expectSameScene(first, readDataSet(path));
    EXPECT_EQ(folder.names(), std::vector<std::string>{"scene.ppm"});

    writeDataSet(second, path, WriteOptions{.overwrite = true});
    expectSameScene(second, readDataSet(path));
    EXPECT_EQ(folder.names(), std::vector<std::string>{"scene.ppm"});
}

TEST(WriteDataSet, RefusesABadSceneWithoutLeavingAFile) {
    TempFolder folder;
    Scene scene = randomScene(5, 8, 6, 255, 20);
    scene.points[3].j = 8;
    const auto path = folder / "scene.ppm";
    try {
        writeDataSet(scene, path);
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_EQ(std::string(error.what())
                      .rfind(path.string() + ": cannot write the data set: point 3", 0),
                  0u)
            << error.what();
    }
    EXPECT_TRUE(folder.names().empty());
}

TEST(WriteDataSetNumbered, CountsUpWhileTheNameIsTaken) {
    TempFolder folder;
    Scene scene = randomScene(3, 4, 3, 255, 5);
    scene.timestamp = 1239650120;
    EXPECT_EQ(writeDataSetNumbered(scene, folder.path()), folder / "1239650120.ppm");
    expectSameScene(scene, readDataSet(folder / "1239650120.ppm"));
    writeFile(folder / "1239650120-2.ppm", "taken");
    EXPECT_EQ(writeDataSetNumbered(scene, folder.path()), folder / "1239650120-3.ppm");
    EXPECT_EQ(readFile(folder / "1239650120-2.ppm"), "taken");
    scene.timestamp = 7;
    EXPECT_EQ(writeDataSetNumbered(scene, folder.path()), folder / "7.ppm");
    EXPECT_EQ(folder.names(), (std::vector<std::string>{"1239650120-2.ppm", "1239650120-3.ppm", "1239650120.ppm", "7.ppm"}));
}

}  // namespace
}  // namespace landsite
