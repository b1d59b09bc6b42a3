// Reads the thesis's data set (Cloud::Open), parsed in place with fast_float / std::from_chars,
// not iostreams (the thesis's ifstream reader took 3.2 s for its 214,971-point file, Table 2). A
// file is read through one buffer of 1 MiB that is reused, not into a fresh buffer of its whole
// size: on this project's machines first touching fresh memory costs about as much as parsing
// what is written in it (docs/performance.md). Every check that bounds an allocation runs before
// the allocation, so a hostile file cannot make us allocate more than a small multiple of its
// length.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

#if LANDSITE_HAVE_FAST_FLOAT
#include <fast_float/fast_float.h>
#endif

#include "landsite/core/Error.h"
#include "landsite/core/MemoryBudget.h"
#include "landsite/io/InputFile.h"
#include "landsite/io/InputText.h"
#include "landsite/io/DataSet.h"

namespace landsite {
namespace {

constexpr int kMaxImageSide = 1 << 15;
constexpr long long kMaxMaxval = 65535;
// The shortest point line there can be: "#0 0 0 0 0 0 0 0 0\n". A point count that needs more bytes
// than the file has left is rejected before anything is allocated for it.
constexpr std::size_t kMinPointLineBytes = 19;
constexpr int kFieldsPerPoint = 9;
constexpr std::size_t kReadChunkBytes = std::size_t{1} << 20;
constexpr std::array<const char*, kFieldsPerPoint> kFieldNames = {
    "x", "y", "z", "r", "g", "b", "i (pixel row)", "j (pixel column)", "d (disparity)"};

bool isBlank(char c) { return c == ' ' || c == '\t'; }
// Netpbm's whitespace between header fields.
bool isPpmSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// The header's fields are set apart by blanks alone: a '\r' or '\f' inside a line is no separator.
std::string_view trimBlanks(std::string_view s) { return trimmed(s, " \t"); }

// The numbers a point line is made of, "-1.4785559" or "82": an optional minus, up to nine
// digits, and an optional point followed by at most ten of them. The units of its last digit and
// the power of ten are exact doubles, so their quotient q is the number correctly rounded to
// double, within half a unit of q's last bit. Float keeps the top 24 of q's 53 bits and rounds
// by the other 29; unless those are exactly half their range, no number within half a unit of q
// rounds otherwise, so the float is the one any correct parser gives. Parsing 1.3 million of these
// in general was a quarter of a one-shot command. Anything else (an exponent, more digits, a
// leading '+' or '.', a tie) returns false, untouched.
bool parseShortDecimal(const char* first, const char* last, float& value, const char*& end) {
    static constexpr double kPowersOfTen[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10};
    constexpr std::uint64_t kDroppedBits = (std::uint64_t{1} << 29) - 1, kHalfOfThem = std::uint64_t{1} << 28;
    const char* p = first;
    const bool negative = p != last && *p == '-';
    if (negative) ++p;
    std::uint64_t units = 0;
    int digits = 0, decimals = 0;
    for (; p != last && isDigit(*p) && digits <= 9; ++p, ++digits) units = units * 10 + std::uint64_t(*p - '0');
    if (digits == 0) return false;
    if (p != last && *p == '.') {
        ++p;
        for (; p != last && isDigit(*p) && digits <= 9; ++p, ++digits, ++decimals)
            units = units * 10 + std::uint64_t(*p - '0');
        if (decimals == 0) return false;
    }
    if (digits > 9 || decimals > 10) return false;
    if (p != last && (isDigit(*p) || *p == '.' || *p == 'e' || *p == 'E')) return false;
    const double q = static_cast<double>(units) / kPowersOfTen[decimals];
    if ((std::bit_cast<std::uint64_t>(q) & kDroppedBits) == kHalfOfThem) return false;
    value = static_cast<float>(negative ? -q : q);
    end = p;
    return true;
}

// Whole numbers of up to nine digits with an optional minus, as std::from_chars reads them;
// false (untouched) for anything else.
bool parseShortInt(const char* first, const char* last, std::int32_t& value, const char*& end) {
    const char* p = first;
    const bool negative = p != last && *p == '-';
    if (negative) ++p;
    std::int32_t magnitude = 0;
    int digits = 0;
    for (; p != last && isDigit(*p) && digits < 9; ++p, ++digits) magnitude = magnitude * 10 + (*p - '0');
    if (digits == 0 || (p != last && isDigit(*p))) return false;
    value = negative ? -magnitude : magnitude;
    end = p;
    return true;
}

bool parseFloat(const char* first, const char* last, float& value, const char*& end) {
    if (parseShortDecimal(first, last, value, end)) return true;
#if LANDSITE_HAVE_FAST_FLOAT
    const auto result = fast_float::from_chars(first, last, value);
#else
    auto result = std::from_chars(first, last, value);
    // fast_float gives inf (or 0) beyond float's range where from_chars reports an error; either
    // way the reader then rejects the value as out of range.
    if (result.ec == std::errc::result_out_of_range) {
        value = std::numeric_limits<float>::quiet_NaN();
        result.ec = std::errc{};
    }
#endif
    end = result.ptr;
    return result.ec == std::errc{};
}

template <typename Int>
bool parseInt(const char* first, const char* last, Int& value, const char*& end) {
    if constexpr (std::is_same_v<Int, std::int32_t>)
        if (parseShortInt(first, last, value, end)) return true;
    const auto result = std::from_chars(first, last, value);
    end = result.ptr;
    return result.ec == std::errc{};
}

// One token that must be an integer of type Int, all of it.
template <typename Int>
bool parseWholeInt(std::string_view token, Int& value) {
    const char* end = nullptr;
    return !token.empty() && parseInt(token.data(), token.data() + token.size(), value, end) &&
           end == token.data() + token.size();
}

// The part of the input at hand, [pos, end): all of it for a buffer in memory; for a file, a
// window of it in a reused buffer, slid along (and grown, for a line longer than the buffer) as
// the parser asks for more. Pointers into the window stay valid until the next ensure() or
// findNewline().
class InputWindow {
public:
    InputWindow(const char* data, std::size_t size) : pos(data), end(data + size), end_of_input_(true) {}
    InputWindow(int fd, std::size_t file_size, std::size_t chunk_bytes, const std::string& name)
        : fd_(fd), file_left_(file_size), chunk_(std::max<std::size_t>(chunk_bytes, 1)), name_(name) {
        const std::size_t capacity = std::min(chunk_, std::max<std::size_t>(file_size, 1));
        buffer_ = std::make_unique_for_overwrite<char[]>(capacity);
        capacity_ = capacity;
        pos = end = buffer_.get();
        end_of_input_ = file_size == 0;
    }

    // At least n bytes from pos, or all that are left: whether there are n.
    bool ensure(std::size_t n) {
        if (static_cast<std::size_t>(end - pos) >= n) return true;
        fill(n);
        return static_cast<std::size_t>(end - pos) >= n;
    }
    bool atEnd() { return !ensure(1); }

    // The first '\n' from pos, read on until there is one; null when the input has none left.
    const char* findNewline() {
        std::size_t scanned = 0;
        for (;;) {
            const auto* newline = static_cast<const char*>(std::memchr(pos + scanned, '\n', end - pos - scanned));
            if (newline) return newline;
            scanned = static_cast<std::size_t>(end - pos);
            if (end_of_input_) return nullptr;
            fill(scanned + chunk_);
        }
    }

    // The bytes from pos to the end of the input (those not read yet included).
    std::size_t remaining() const { return static_cast<std::size_t>(end - pos) + file_left_; }

    const char* pos;
    const char* end;

private:
    // Slides what is at hand to the buffer's start, grows the buffer if `wanted` bytes would not
    // fit, and reads until there are `wanted` or the file ends.
    void fill(std::size_t wanted) {
        if (end_of_input_) return;
        const auto have = static_cast<std::size_t>(end - pos);
        wanted = std::min(wanted, have + file_left_);
        if (wanted > capacity_) {
            const std::size_t capacity = std::min(std::max(wanted, 2 * capacity_), have + file_left_);
            auto bigger = std::make_unique_for_overwrite<char[]>(capacity);
            std::memcpy(bigger.get(), pos, have);
            buffer_ = std::move(bigger);
            capacity_ = capacity;
        } else if (pos != buffer_.get()) {
            std::memmove(buffer_.get(), pos, have);
        }
        pos = buffer_.get();
        end = pos + have;
        char* free = buffer_.get() + have;
        // Read as much as fits (at most what fstat said the file holds), at least `wanted`.
        while (file_left_ > 0 && static_cast<std::size_t>(end - pos) < capacity_) {
            const std::size_t room = std::min(capacity_ - static_cast<std::size_t>(end - pos), file_left_);
            const ssize_t got = ::read(fd_, free, room);
            if (got < 0 && errno == EINTR) continue;
            if (got < 0) throw InputError(name_ + ": cannot read: " + std::strerror(errno));
            if (got == 0) {  // the file shrank while we read it: parse what is there
                file_left_ = 0;
                break;
            }
            free += got;
            end += got;
            file_left_ -= static_cast<std::size_t>(got);
            if (static_cast<std::size_t>(end - pos) >= wanted) break;
        }
        end_of_input_ = file_left_ == 0;
    }

    int fd_ = -1;
    std::size_t file_left_ = 0;  // bytes of the file not read yet
    std::size_t chunk_ = 0;
    std::size_t capacity_ = 0;
    std::unique_ptr<char[]> buffer_;
    bool end_of_input_ = false;
    std::string name_;
};

class DataSetParser {
public:
    DataSetParser(InputWindow& input, const std::string& name) : in_(input), name_(name) {}

    Scene parse() {
        if (in_.atEnd()) failFile("empty file, expected a P6 data set");
        Scene scene;
        readMagic();
        scene.timestamp = readKeyLine({"time"}, "'#time=<seconds>'");
        const long long count = readKeyLine({"point", "count"}, "'#pointcount=<number of points>'");
        if (count < 0) fail(line_, "point count " + std::to_string(count) + " is negative");
        const std::size_t left = in_.remaining();
        if (static_cast<unsigned long long>(count) > left / kMinPointLineBytes) {
            fail(line_, "point count " + std::to_string(count) + " cannot be right: the " +
                            std::to_string(left) + " bytes left in the file hold at most " +
                            std::to_string(left / kMinPointLineBytes) + " point lines");
        }
        firstPointLine_ = line_ + 1;
        readPoints(static_cast<std::size_t>(count), scene.points);
        readImage(scene.image);
        checkPixelIndices(scene);
        return scene;
    }

private:
    [[noreturn]] void failFile(const std::string& what) const {
        throw InputError(name_ + ": " + what);
    }
    [[noreturn]] void fail(long long line, const std::string& what) const {
        failFile("line " + std::to_string(line) + ": " + what);
    }

    // The next header line without its LF or CRLF. `expected` says what should be there, for the
    // message when the file stops short.
    std::string_view nextLine(const std::string& expected) {
        if (in_.atEnd()) {
            failFile("truncated header: the file ends after line " + std::to_string(line_) +
                     ", expected " + expected);
        }
        ++line_;
        const char* newline = in_.findNewline();
        if (newline == nullptr) {
            fail(line_, "truncated header: the file ends inside this line, expected " + expected +
                            " ending in a newline");
        }
        std::string_view line(in_.pos, newline - in_.pos);
        in_.pos = newline + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        return line;
    }

    void readMagic() {
        in_.ensure(8);
        const char* begin = in_.pos;
        const std::ptrdiff_t size = in_.end - begin;
        if (size >= 2 && begin[0] == 'P' && begin[1] == '3') {
            failFile("a plain (ASCII) PPM, P3; a data set is a binary PPM, P6");
        }
        if (size < 2 || begin[0] != 'P' || begin[1] != '6') {
            failFile("not a P6 data set: it starts with " +
                     quotedInput(std::string_view(begin, std::min<std::ptrdiff_t>(size, 8))) + ", not 'P6'");
        }
        const std::string_view line = nextLine("'P6'");
        if (trimBlanks(line) != "P6") {
            fail(line_, "expected 'P6' alone on the first line, got " + quotedInput(line));
        }
    }

    // "#time=123", "# time = 123", "#pointcount=5", "# point count = 5": a '#', the key's words
    // with optional blanks before, between and after them, '=', and an integer.
    long long readKeyLine(std::initializer_list<std::string_view> words,
                          const std::string& expected) {
        const std::string_view line = nextLine(expected);
        std::string_view rest = line;
        bool matches = !rest.empty() && rest.front() == '#';
        if (matches) rest.remove_prefix(1);
        for (const std::string_view word : words) {
            rest = trimBlanks(rest);
            if (!matches || rest.substr(0, word.size()) != word) {
                matches = false;
                break;
            }
            rest.remove_prefix(word.size());
        }
        rest = trimBlanks(rest);
        if (!matches || rest.empty() || rest.front() != '=') {
            fail(line_, "expected " + expected + ", got " + quotedInput(line));
        }
        const std::string_view value = trimBlanks(rest.substr(1));
        long long number = 0;
        if (!parseWholeInt(value, number)) {
            fail(line_, "expected an integer after '=', got " + quotedInput(value));
        }
        return number;
    }

    void readPoints(std::size_t count, std::vector<Point>& points) {
        // The points are the largest fresh memory a one-shot command touches (7.7 MB for 214,971).
        reserveInHugePages(points, count);
        points.resize(count);
        for (std::size_t k = 0; k < count; ++k) {
            if (in_.atEnd() || *in_.pos != '#') {
                const std::string what = "point count is " + std::to_string(count) + " but only " +
                                         std::to_string(k) + " point lines follow";
                if (in_.atEnd()) failFile(what + " before the file ends");
                // Show what is there instead.
                const char* newline = in_.findNewline();
                const std::string_view there(in_.pos, (newline ? newline : in_.end) - in_.pos);
                fail(line_ + 1, what + "; this line is " + quotedInput(there));
            }
            const std::string_view line = nextLine("a point line");
            if (!parsePointQuickly(line.data() + 1, line.data() + line.size(), points[k])) {
                explainBadPointLine(line.substr(1));
            }
        }
        if (!in_.atEnd() && *in_.pos == '#') {
            fail(line_ + 1, "point count is " + std::to_string(count) +
                                " but more point lines follow (a comment here is taken as one)");
        }
    }

    // The common case, with no allocation: nine numbers separated by blanks. Anything unusual
    // returns false and explainBadPointLine says what.
    static bool parsePointQuickly(const char* p, const char* end, Point& point) {
        float* const floats[] = {&point.x, &point.y, &point.z, &point.r, &point.g, &point.b};
        std::int32_t* const ints[] = {&point.i, &point.j, &point.d};
        const char* next = nullptr;
        for (float* value : floats) {
            while (p != end && isBlank(*p)) ++p;
            if (!parseFloat(p, end, *value, next) || !std::isfinite(*value)) return false;
            if (next != end && !isBlank(*next)) return false;
            p = next;
        }
        for (std::int32_t* value : ints) {
            while (p != end && isBlank(*p)) ++p;
            if (!parseInt(p, end, *value, next)) return false;
            if (next != end && !isBlank(*next)) return false;
            p = next;
        }
        while (p != end && isBlank(*p)) ++p;
        return p == end;
    }

    [[noreturn]] void explainBadPointLine(std::string_view text) const {
        std::vector<std::string_view> tokens;
        std::size_t k = 0;
        while (k < text.size()) {
            while (k < text.size() && isBlank(text[k])) ++k;
            const std::size_t start = k;
            while (k < text.size() && !isBlank(text[k])) ++k;
            if (k > start) tokens.push_back(text.substr(start, k - start));
        }
        if (tokens.size() != kFieldsPerPoint) {
            fail(line_, "expected 9 numbers in a point line, got " + std::to_string(tokens.size()));
        }
        for (std::size_t field = 0; field < 6; ++field) {
            const std::string_view token = tokens[field];
            float value = 0;
            const char* end = nullptr;
            if (!parseFloat(token.data(), token.data() + token.size(), value, end) ||
                end != token.data() + token.size()) {
                fail(line_, std::string(kFieldNames[field]) + " is not a number: " + quotedInput(token));
            }
            if (!std::isfinite(value)) {
                fail(line_, std::string(kFieldNames[field]) +
                                " is not a finite float (NaN, infinite or out of range): " +
                                quotedInput(token));
            }
        }
        for (std::size_t field = 6; field < kFieldsPerPoint; ++field) {
            const std::string_view token = tokens[field];
            std::int32_t value = 0;
            const char* end = nullptr;
            const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
            end = result.ptr;
            if (result.ec == std::errc::result_out_of_range) {
                fail(line_, std::string(kFieldNames[field]) +
                                " is out of the 32-bit range: " + quotedInput(token));
            }
            if (result.ec != std::errc{} || end != token.data() + token.size()) {
                fail(line_,
                     std::string(kFieldNames[field]) + " is not an integer: " + quotedInput(token));
            }
        }
        fail(line_, "unreadable point line");  // not reached: one of the fields above failed
    }

    // A positive decimal header number (width, height, maxval) after any whitespace.
    long long readHeaderNumber(const char* what) {
        while (!in_.atEnd() && isPpmSpace(*in_.pos)) {
            if (*in_.pos == '\n') ++line_;
            ++in_.pos;
        }
        if (in_.atEnd()) {
            failFile("truncated header: the file ends after line " + std::to_string(line_) +
                     ", expected the image " + what);
        }
        // The number's characters are collected as they are read: the window may slide under them.
        std::string digits;
        while (!in_.atEnd() && isDigit(*in_.pos)) digits.push_back(*in_.pos++);
        if (digits.size() > 9) {  // more than any limit below, and more than a long long could hold
            fail(line_ + 1, std::string("the image ") + what + " " + quotedInput(digits) + " is far too large");
        }
        long long value = 0;
        for (const char c : digits) value = value * 10 + (c - '0');
        if (digits.empty() || (!in_.atEnd() && !isPpmSpace(*in_.pos))) {
            std::string token = digits;
            while (!in_.atEnd() && !isPpmSpace(*in_.pos)) token.push_back(*in_.pos++);
            fail(line_ + 1, std::string("expected the image ") + what + " (a positive integer), got " +
                                quotedInput(token));
        }
        return value;
    }

    void readImage(Image& image) {
        const long long width = readHeaderNumber("width");
        const long long height = readHeaderNumber("height");
        const long long sizeLine = line_ + 1;
        const long long maxval = readHeaderNumber("maxval");
        const long long maxvalLine = line_ + 1;
        const std::string size = std::to_string(width) + " x " + std::to_string(height);
        if (width == 0 || height == 0) fail(sizeLine, "image size " + size + " is empty");
        if (width > kMaxImageSide || height > kMaxImageSide) {
            fail(sizeLine, "image size " + size + " is larger than the limit of " +
                               std::to_string(kMaxImageSide) + " pixels per side");
        }
        if (maxval == 0 || maxval > kMaxMaxval) {
            fail(maxvalLine, "maxval " + std::to_string(maxval) + " is outside 1..65535");
        }
        const std::size_t bytesPerSample = maxval > 255 ? 2 : 1;
        const auto samples = static_cast<std::size_t>(width * height * 3);
        const std::size_t expected = samples * bytesPerSample;
        const std::string layout = size + " x 3 samples of " + std::to_string(bytesPerSample) +
                                   (bytesPerSample == 1 ? " byte" : " bytes");
        // Netpbm puts exactly one whitespace byte after maxval. A CRLF file has two there; which
        // one it is follows from the size, as the pixel data must end the file.
        if (in_.atEnd())
            failFile("pixel data missing: expected " + std::to_string(expected) + " bytes (" +
                     layout + ")");
        in_.ensure(2);
        const std::size_t afterOne = in_.remaining() - 1;
        std::size_t skip = 1;
        if (*in_.pos == '\r' && afterOne >= 1 && in_.pos[1] == '\n' && afterOne - 1 == expected) ++skip;
        std::size_t present = in_.remaining() - skip;
        // All of the pixel data at hand (a file that shrank while we read it gives less).
        if (present == expected && !in_.ensure(skip + expected))
            present = static_cast<std::size_t>(in_.end - in_.pos) - skip;
        if (present < expected) {
            failFile("pixel data is short: expected " + std::to_string(expected) + " bytes (" +
                     layout + "), found " + std::to_string(present));
        }
        if (present > expected) {
            failFile(std::to_string(present - expected) +
                     " bytes of trailing data after the pixel data (" + layout + ")");
        }

        image = Image(static_cast<int>(width), static_cast<int>(height), static_cast<int>(maxval));
        const auto* bytes = reinterpret_cast<const unsigned char*>(in_.pos + skip);
        std::uint16_t largest = 0;
        if (bytesPerSample == 1) {
            for (std::size_t k = 0; k < samples; ++k) {
                image.rgb[k] = bytes[k];
                largest = std::max<std::uint16_t>(largest, bytes[k]);
            }
        } else {
            for (std::size_t k = 0; k < samples; ++k) {
                const auto sample =
                    static_cast<std::uint16_t>((bytes[2 * k] << 8) | bytes[2 * k + 1]);
                image.rgb[k] = sample;
                largest = std::max(largest, sample);
            }
        }
        if (largest > maxval) {
            std::size_t k = 0;
            while (image.rgb[k] <= maxval) ++k;
            const std::size_t pixel = k / 3;
            failFile("pixel sample " + std::to_string(image.rgb[k]) + " at row " +
                     std::to_string(pixel / width) + ", column " + std::to_string(pixel % width) +
                     " is larger than maxval " + std::to_string(maxval));
        }
    }

    void checkPixelIndices(const Scene& scene) const {
        const int width = scene.image.width;
        const int height = scene.image.height;
        for (std::size_t k = 0; k < scene.points.size(); ++k) {
            const Point& p = scene.points[k];
            if (p.i < 0 || p.i >= height || p.j < 0 || p.j >= width) {
                fail(firstPointLine_ + static_cast<long long>(k),
                     "pixel (row i=" + std::to_string(p.i) + ", column j=" + std::to_string(p.j) +
                         ") is outside the " + std::to_string(width) + " x " +
                         std::to_string(height) + " image");
            }
        }
    }

    InputWindow& in_;
    const std::string& name_;
    long long line_ = 0;  // lines read so far
    long long firstPointLine_ = 0;
};

// Closes the descriptor on every way out of readDataSet.
struct FileDescriptor {
    int fd = -1;
    ~FileDescriptor() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

Scene parseDataSet(const char* data, std::size_t size, const std::string& name) {
    InputWindow input(data, size);
    return DataSetParser(input, name).parse();
}

namespace detail {

Scene readDataSet(const std::filesystem::path& path, std::size_t chunk_bytes) {
    const std::string name = path.string();
    requireRegularFile(path, "a data set file");
    // Non-blocking, and checked again once open, should the path have become something else since
    // the check (a FIFO would block a plain open): a regular file reads the same.
    FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
    if (file.fd < 0) throw InputError(name + ": cannot open: " + std::strerror(errno));
    struct stat info {};
    if (::fstat(file.fd, &info) != 0) throw InputError(name + ": cannot read: " + std::strerror(errno));
    if (!S_ISREG(info.st_mode)) throw InputError(name + ": is no longer a regular file");
    InputWindow input(file.fd, static_cast<std::size_t>(info.st_size), chunk_bytes, name);
    return DataSetParser(input, name).parse();
}

}  // namespace detail

Scene readDataSet(const std::filesystem::path& path) { return detail::readDataSet(path, kReadChunkBytes); }

}  // namespace landsite
