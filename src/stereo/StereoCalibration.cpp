#include "landsite/stereo/StereoCalibration.h"

#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "landsite/core/Error.h"
#include "landsite/io/InputFile.h"
#include "landsite/io/InputText.h"
#include "landsite/io/AtomicFile.h"

namespace landsite {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& what) {
    throw InputError(name + ": " + what);
}

double parseNumber(const std::string& token, const std::string& name, const std::string& key) {
    const std::string t(trimmed(token));
    try {
        std::size_t used = 0;
        const double v = std::stod(t, &used);
        if (used != t.size() || !std::isfinite(v)) throw std::invalid_argument(t);
        return v;
    } catch (const std::exception&) {
        fail(name, "'" + key + "' is not a number: " + quotedInput(t));
    }
}

// "[ f 0 cx ; 0 f cy ; 0 0 1 ]" -> 3x3 CV_64F.
cv::Mat parseBracketMatrix(const std::string& value, const std::string& name, const std::string& key) {
    std::string v(trimmed(value));
    if (v.size() < 2 || v.front() != '[' || v.back() != ']')
        fail(name, "'" + key + "' should be a matrix in brackets, like [f 0 cx; 0 f cy; 0 0 1]");
    v = v.substr(1, v.size() - 2);
    std::vector<std::vector<double>> rows(1);
    std::string token;
    auto flush = [&] {
        if (!trimmed(token).empty()) rows.back().push_back(parseNumber(token, name, key));
        token.clear();
    };
    for (char c : v) {
        if (c == ';') {
            flush();
            rows.emplace_back();
        } else if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
            flush();
        } else {
            token += c;
        }
    }
    flush();
    if (rows.size() != 3) fail(name, "'" + key + "' should have 3 rows, has " + std::to_string(rows.size()));
    cv::Mat m(3, 3, CV_64F);
    for (int r = 0; r < 3; ++r) {
        if (rows[r].size() != 3)
            fail(name, "'" + key + "' row " + std::to_string(r + 1) + " should have 3 numbers");
        for (int c = 0; c < 3; ++c) m.at<double>(r, c) = rows[r][c];
    }
    return m;
}

cv::Mat projection(double f, double cx, double cy, double tx) {
    cv::Mat p = (cv::Mat_<double>(3, 4) << f, 0, cx, tx, 0, f, cy, 0, 0, 0, 1, 0);
    return p;
}

// The Q of cv::stereoRectify for a horizontal rig: X = (x - cx1) / W, Z = f / W,
// W = (d + cx2 - cx1) / baseline.
cv::Mat disparityToDepth(const RectifiedGeometry& g) {
    cv::Mat q = cv::Mat::zeros(4, 4, CV_64F);
    q.at<double>(0, 0) = 1;
    q.at<double>(0, 3) = -g.cx_left;
    q.at<double>(1, 1) = 1;
    q.at<double>(1, 3) = -g.cy;
    q.at<double>(2, 3) = g.f;
    q.at<double>(3, 2) = 1.0 / g.baseline;
    q.at<double>(3, 3) = (g.cx_right - g.cx_left) / g.baseline;
    return q;
}

// Numbers that are each finite can still overflow in the products the projections and Q are made
// of (f times the baseline, one over a tiny baseline).
void requireFiniteProjections(const StereoCalibration& c, const std::string& name) {
    for (const cv::Mat* m : {&c.P1, &c.P2, &c.Q})
        if (!m->empty() && !cv::checkRange(*m)) fail(name, "holds numbers too large to project with");
}

bool looksLikeMiddlebury(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        const auto eq = line.find('=');
        if (eq != std::string::npos && trimmed(line.substr(0, eq)) == "cam0") return true;
    }
    return false;
}

// An !!opencv-matrix, or a plain list of numbers (shaped with `rows` rows when it divides).
// "name: n n n ..." lines (the KIT Karlsruhe sequences' calib.txt): the numbers of `key`, if the
// line holds only numbers.
std::optional<std::vector<double>> numbersAfter(const std::string& text, const std::string& key) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        line = std::string(trimmed(line));
        if (line.rfind(key + ":", 0) != 0) continue;
        std::istringstream values(line.substr(key.size() + 1));
        std::vector<double> numbers;
        std::string token;
        while (values >> token) {
            try {
                std::size_t used = 0;
                numbers.push_back(std::stod(token, &used));
                if (used != token.size()) return std::nullopt;
            } catch (const std::exception&) {
                return std::nullopt;
            }
        }
        return numbers;
    }
    return std::nullopt;
}

// A key given twice is a calibration edited by hand, or two pasted into one: which to believe is
// not for a reader to guess (OpenCV's and a map's would silently take one of them).
void refuseRepeatedLineKeys(const std::string& text, char separator, const std::string& name) {
    std::istringstream in(text);
    std::string line;
    std::set<std::string> seen;
    while (std::getline(in, line)) {
        line = std::string(trimmed(line));
        if (line.empty() || line[0] == '#') continue;
        const auto at = line.find(separator);
        if (at == std::string::npos) continue;
        const std::string key(trimmed(line.substr(0, at)));
        if (!seen.insert(key).second) fail(name, quotedInput(key) + " is given twice");
    }
}

bool looksLikeRowMajorLines(const std::string& text) {
    for (const char* key : {"P2_roi", "P2"}) {
        const auto n = numbersAfter(text, key);
        if (n && n->size() == 12) return true;
    }
    return false;
}

// The rectified projections of a "name: values" file: P1_roi P2_roi (images cropped to the
// calibration's region of interest) when present, else P1 P2.
StereoCalibration parseRowMajorLines(const std::string& text, const std::string& name) {
    refuseRepeatedLineKeys(text, ':', name);
    const bool roi = numbersAfter(text, "P1_roi") && numbersAfter(text, "P2_roi");
    StereoCalibration c;
    c.source = name;
    for (auto [key, target] : {std::pair{roi ? "P1_roi" : "P1", &c.P1}, {roi ? "P2_roi" : "P2", &c.P2}}) {
        const auto n = numbersAfter(text, key);
        if (!n || n->size() != 12) fail(name, std::string("'") + key + "' should be 12 numbers (a 3x4 projection, by rows)");
        for (const double v : *n)
            if (!std::isfinite(v)) fail(name, std::string("'") + key + "' holds a number that is not finite");
        *target = cv::Mat(*n, true).reshape(1, 3);
    }
    c.Q = disparityToDepth(c.geometry());
    requireFiniteProjections(c, name);
    return c;
}

// The data set's limit: images the stereo pipeline makes must fit it.
constexpr int kMaxImageSide = 1 << 15;

// The largest matrix a calibration holds is Q (4x4) or a distortion of 14 coefficients.
constexpr int kMaxMatrixSide = 16;

// OpenCV allocates an !!opencv-matrix's rows x cols before it counts the data, so a mistyped or
// hostile size would make it allocate gigabytes: the shape is checked first.
bool hasCalibrationMatrixShape(const cv::FileNode& node) {
    const cv::FileNode rows = node["rows"], cols = node["cols"];
    if (!node.isMap() || !rows.isInt() || !cols.isInt()) return false;
    const int r = static_cast<int>(rows), c = static_cast<int>(cols);
    return r >= 1 && r <= kMaxMatrixSide && c >= 1 && c <= kMaxMatrixSide;
}

cv::Mat readMatrix(const cv::FileStorage& fs, const char* key, const std::string& name, int rows) {
    cv::Mat m;
    const cv::FileNode node = fs[key];
    if (node.empty()) return m;
    try {
        if (node.isSeq()) {
            std::vector<double> values;
            for (const cv::FileNode& v : node) {
                if (!v.isReal() && !v.isInt()) fail(name, std::string("'") + key + "' should hold numbers only");
                values.push_back(static_cast<double>(v));
            }
            m = cv::Mat(values, true).reshape(1, 1);
            if (rows > 1 && !values.empty() && values.size() % rows == 0) m = m.reshape(1, rows);
        } else if (hasCalibrationMatrixShape(node)) {
            node >> m;
        }
    } catch (const cv::Exception&) {
        m.release();
    }
    if (m.empty()) fail(name, std::string("'") + key + "' is not a matrix");
    m.convertTo(m, CV_64F);
    if (!cv::checkRange(m)) fail(name, std::string("'") + key + "' holds a number that is not finite");
    return m;
}

void expectSize(const cv::Mat& m, int rows, int cols, const char* key, const std::string& name) {
    if (m.rows != rows || m.cols != cols)
        fail(name, std::string("'") + key + "' should be " + std::to_string(rows) + "x" +
                       std::to_string(cols) + ", is " + std::to_string(m.rows) + "x" + std::to_string(m.cols));
}

void expectDistortion(cv::Mat& d, const char* key, const std::string& name) {
    const int n = static_cast<int>(d.total());
    if ((d.rows != 1 && d.cols != 1) || (n != 4 && n != 5 && n != 8 && n != 12 && n != 14))
        fail(name, std::string("'") + key + "' should hold 4, 5, 8, 12 or 14 distortion coefficients");
    d = d.reshape(1, 1);
}

bool startsWithXmlSignature(const std::string& text) {
    const std::string_view bom = "\xef\xbb\xbf";
    std::string_view start = text;
    if (start.substr(0, bom.size()) == bom) start.remove_prefix(bom.size());
    return start.substr(0, 5) == "<?xml";
}

// Whether a YAML text has a line indented less than its first key. OpenCV 4.6's YAML parser loops
// for ever on some such texts (" a: d\nb: -\nR" and "---,:1\n--1-\nR", whose first key stands
// after the document's "---"; both found by the calibration fuzzer), and no file it writes has one:
// its "---" stands alone and its top-level keys start in the first column.
bool indentedLessThanItsFirstKey(const std::string& text) {
    std::istringstream lines(text);
    std::string line;
    std::optional<std::size_t> first;
    while (std::getline(lines, line)) {
        const std::size_t indent = line.find_first_not_of(" \t\r");
        if (indent == std::string::npos || line[indent] == '#') continue;  // blank, or a comment
        if (!first && line.compare(indent, 1, "%") == 0) continue;
        if (!first && line.compare(indent, 3, "---") == 0) {
            const std::size_t after = line.find_first_not_of(" \t\r", indent + 3);
            if (after != std::string::npos && line[after] != '#') first = after;
            continue;
        }
        if (!first)
            first = indent;
        else if (indent < *first)
            return true;
    }
    return false;
}

// OpenCV 4.6's XML parser dereferences a null pointer when the text ends inside a tag
// (`<P1 type_id=`), and it reads only up to a NUL byte, which can end the text there: such text is
// refused before OpenCV sees it. A calibration is text, and a whole XML one ends with its closing tag.
void refuseWhatFileStorageCrashesOn(const std::string& text, const std::string& name) {
    if (text.find('\0') != std::string::npos) fail(name, "holds a NUL byte: not a calibration file");
    const std::string_view closing = "</opencv_storage>";
    const std::string end(trimmed(text));
    if (startsWithXmlSignature(text) &&
        (end.size() < closing.size() || end.compare(end.size() - closing.size(), closing.size(), closing) != 0))
        fail(name, "is cut short: an OpenCV XML file ends with </opencv_storage>");
    // What is neither XML nor JSON OpenCV reads as YAML.
    const bool yaml = !end.empty() && end.front() != '<' && end.front() != '{';
    if (yaml && indentedLessThanItsFirstKey(text))
        fail(name, "is not a well-formed calibration YAML file: a line is indented less than its first key");
}

StereoCalibration parseFileStorage(const std::string& text, const std::string& name) {
    refuseWhatFileStorageCrashesOn(text, name);
    cv::FileStorage fs;
    try {
        fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    } catch (const std::exception&) {
        // OpenCV's parser throws cv::Exception for what it finds malformed, and std::length_error
        // and the like where its own checks fall short (an !!opencv-matrix entry without a name).
        fail(name, "not an OpenCV calibration file (YAML/XML) nor a Middlebury calib.txt");
    }
    if (!fs.isOpened()) fail(name, "not an OpenCV calibration file (YAML/XML) nor a Middlebury calib.txt");
    {
        std::set<std::string> seen;
        for (const cv::FileNode& node : fs.root())
            if (!seen.insert(node.name()).second) fail(name, quotedInput(node.name()) + " is given twice");
    }

    StereoCalibration c;
    c.source = name;
    c.M1 = readMatrix(fs, "M1", name, 3);
    c.D1 = readMatrix(fs, "D1", name, 1);
    c.M2 = readMatrix(fs, "M2", name, 3);
    c.D2 = readMatrix(fs, "D2", name, 1);
    c.R = readMatrix(fs, "R", name, 3);
    c.T = readMatrix(fs, "T", name, 3);
    c.R1 = readMatrix(fs, "R1", name, 3);
    c.R2 = readMatrix(fs, "R2", name, 3);
    c.P1 = readMatrix(fs, "P1", name, 3);
    c.P2 = readMatrix(fs, "P2", name, 3);
    c.Q = readMatrix(fs, "Q", name, 4);

    int width = 0, height = 0, ndisp = 0;
    if (!fs["image_width"].empty()) fs["image_width"] >> width;
    if (!fs["image_height"].empty()) fs["image_height"] >> height;
    if (!fs["num_disparities"].empty()) fs["num_disparities"] >> ndisp;
    if ((width > 0) != (height > 0) || width < 0 || height < 0)
        fail(name, "image_width and image_height must both be positive");
    c.image_size = cv::Size(width, height);
    c.num_disparities = std::max(0, ndisp);

    const bool any_raw = !c.M1.empty() || !c.D1.empty() || !c.M2.empty() || !c.D2.empty();
    const bool all_raw = !c.M1.empty() && !c.D1.empty() && !c.M2.empty() && !c.D2.empty();
    if (any_raw && !all_raw) fail(name, "has some of M1 D1 M2 D2 but not all four");
    if (all_raw) {
        expectSize(c.M1, 3, 3, "M1", name);
        expectSize(c.M2, 3, 3, "M2", name);
        expectDistortion(c.D1, "D1", name);
        expectDistortion(c.D2, "D2", name);
        if (c.R1.empty() || c.R2.empty() || c.P1.empty() || c.P2.empty()) {
            if (c.R.empty() || c.T.empty())
                fail(name, "has the cameras M1 D1 M2 D2 but not their pose R T nor R1 R2 P1 P2 "
                           "(run `landsite calibrate` on chessboard pairs to get them)");
        }
    }
    if (!c.R.empty()) expectSize(c.R, 3, 3, "R", name);
    if (!c.T.empty()) {
        if (c.T.total() != 3) fail(name, "'T' should hold 3 numbers");
        c.T = c.T.reshape(1, 3);
        if (!(cv::norm(c.T) > 0)) fail(name, "'T' is zero: the two cameras would sit at one place (no baseline)");
    }
    if (all_raw)
        for (auto [m, key] : {std::pair{&c.M1, "M1"}, {&c.M2, "M2"}})
            if (!(m->at<double>(0, 0) > 0 && m->at<double>(1, 1) > 0))
                fail(name, std::string("'") + key + "' needs positive focal lengths (fx, fy on its diagonal)");
    if (!c.R1.empty()) expectSize(c.R1, 3, 3, "R1", name);
    if (!c.R2.empty()) expectSize(c.R2, 3, 3, "R2", name);
    if (!c.P1.empty()) expectSize(c.P1, 3, 4, "P1", name);
    if (!c.P2.empty()) expectSize(c.P2, 3, 4, "P2", name);
    if (!c.Q.empty()) expectSize(c.Q, 4, 4, "Q", name);
    if (!all_raw) {
        if (c.P1.empty() || c.P2.empty())
            fail(name, "has neither the cameras (M1 D1 M2 D2 R T) nor the rectified projections (P1 P2)");
        if (!c.R1.empty() || !c.R2.empty()) {
            // R1 R2 without the cameras cannot be applied; the images must be rectified already.
            c.R1.release();
            c.R2.release();
        }
    }
    if (c.hasRectification()) {
        const RectifiedGeometry g = c.geometry();  // validates P1 P2
        // P2's baseline is |T| in T's units when the rectification was made from this R and T
        // (cv::stereoRectify); a P2 from another calibration would give another scale.
        if (!c.T.empty()) {
            const double t = cv::norm(c.T);
            if (std::abs(g.baseline - t) > 0.01 * t) {
                std::ostringstream why;
                why << "P2's baseline (" << g.baseline << ") and T's length (" << t
                    << ") disagree: the rectification is not of these cameras";
                fail(name, why.str());
            }
        }
        if (c.Q.empty()) c.Q = disparityToDepth(g);
        requireFiniteProjections(c, name);
    }
    return c;
}

std::string readText(const std::filesystem::path& path) { return readInputFile(path, "a calibration file"); }

}  // namespace

RectifiedGeometry StereoCalibration::geometry() const {
    const std::string name = source.empty() ? std::string("calibration") : source;
    if (!hasRectification()) fail(name, "has no rectified projections P1 P2 yet");
    RectifiedGeometry g;
    g.f = P1.at<double>(0, 0);
    g.cx_left = P1.at<double>(0, 2);
    g.cx_right = P2.at<double>(0, 2);
    g.cy = P1.at<double>(1, 2);
    if (!(g.f > 0) || std::abs(P2.at<double>(0, 0) - g.f) > 1e-6 * g.f)
        fail(name, "P1 and P2 should share one positive focal length");
    if (std::abs(P2.at<double>(1, 3)) > std::abs(P2.at<double>(0, 3)))
        fail(name, "describes a vertical stereo rig; only side-by-side rigs are supported");
    g.baseline = -P2.at<double>(0, 3) / g.f;
    if (!(g.baseline > 0))
        fail(name, "P2 puts the second camera to the left of the first (P2[0][3] must be negative: "
                   "is the pair swapped?)");
    if (!std::isfinite(g.baseline) || !std::isfinite(g.cx_left) || !std::isfinite(g.cx_right) || !std::isfinite(g.cy))
        fail(name, "P1 and P2 hold numbers that are not finite or too large");
    return g;
}

StereoCalibration parseMiddleburyCalibration(const std::string& text, const std::string& name) {
    std::map<std::string, std::string> values;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        line = std::string(trimmed(line));
        if (line.empty() || line[0] == '#') continue;
        const auto eq = line.find('=');
        if (eq == std::string::npos) fail(name, "line " + quotedInput(line) + " is not key=value");
        const std::string key(trimmed(line.substr(0, eq)));
        if (!values.emplace(key, trimmed(line.substr(eq + 1))).second) fail(name, quotedInput(key) + " is given twice");
    }
    auto get = [&](const char* key) -> const std::string& {
        auto it = values.find(key);
        if (it == values.end() || it->second.empty()) fail(name, std::string("has no '") + key + "'");
        return it->second;
    };
    const cv::Mat cam0 = parseBracketMatrix(get("cam0"), name, "cam0");
    const cv::Mat cam1 = parseBracketMatrix(get("cam1"), name, "cam1");
    const double baseline_mm = parseNumber(get("baseline"), name, "baseline");
    if (!(baseline_mm > 0)) fail(name, "'baseline' must be positive (millimetres)");

    RectifiedGeometry g;
    g.f = cam0.at<double>(0, 0);
    g.cx_left = cam0.at<double>(0, 2);
    g.cx_right = cam1.at<double>(0, 2);
    g.cy = cam0.at<double>(1, 2);
    g.baseline = baseline_mm / 1000.0;
    if (!(g.f > 0)) fail(name, "cam0's focal length must be positive");
    if (std::abs(cam1.at<double>(0, 0) - g.f) > 1e-6 * g.f || std::abs(cam1.at<double>(1, 2) - g.cy) > 1e-6)
        fail(name, "cam0 and cam1 should share f and cy (a rectified pair)");
    if (values.count("doffs")) {
        const double doffs = parseNumber(values["doffs"], name, "doffs");
        if (std::abs(doffs - (g.cx_right - g.cx_left)) > 0.01)
            fail(name, "'doffs' should equal cam1's cx minus cam0's cx");
    }

    StereoCalibration c;
    c.source = name;
    c.P1 = projection(g.f, g.cx_left, g.cy, 0);
    c.P2 = projection(g.f, g.cx_right, g.cy, -g.f * g.baseline);
    c.Q = disparityToDepth(g);
    if (values.count("width") || values.count("height")) {
        const double w = parseNumber(get("width"), name, "width");
        const double h = parseNumber(get("height"), name, "height");
        if (!(w >= 1 && h >= 1 && w <= kMaxImageSide && h <= kMaxImageSide))
            fail(name, "'width' and 'height' must be positive, at most " + std::to_string(kMaxImageSide));
        c.image_size = cv::Size(static_cast<int>(w), static_cast<int>(h));
    }
    if (values.count("ndisp")) {
        const double n = parseNumber(values["ndisp"], name, "ndisp");
        if (n < 1 || n > 4096) fail(name, "'ndisp' must be between 1 and 4096");
        c.num_disparities = static_cast<int>(n);
    }
    requireFiniteProjections(c, name);
    return c;
}

StereoCalibration parseStereoCalibration(const std::string& text, const std::string& name) {
    if (trimmed(text).empty()) fail(name, "is empty");
    if (looksLikeMiddlebury(text)) return parseMiddleburyCalibration(text, name);
    if (looksLikeRowMajorLines(text)) return parseRowMajorLines(text, name);
    try {
        return parseFileStorage(text, name);
    } catch (const cv::Exception& e) {
        fail(name, "not a readable OpenCV calibration file: " + e.err);
    }
}

StereoCalibration readStereoCalibration(const std::filesystem::path& path) {
    return parseStereoCalibration(readText(path), path.string());
}

void completeRectification(StereoCalibration& c, cv::Size size) {
    if (!c.needsRectification() || (!c.R1.empty() && !c.R2.empty() && c.hasRectification())) return;
    if (!c.image_size.empty()) size = c.image_size;
    if (size.empty()) fail(c.source, "has no image size and none was given");
    try {
        cv::stereoRectify(c.M1, c.D1, c.M2, c.D2, size, c.R, c.T, c.R1, c.R2, c.P1, c.P2, c.Q,
                          cv::CALIB_ZERO_DISPARITY, 0, size);
    } catch (const cv::Exception& e) {
        fail(c.source, std::string("cannot be rectified: ") + e.err);
    }
    c.image_size = size;
    (void)c.geometry();  // a vertical or swapped rig fails here, with its reason
    requireFiniteProjections(c, c.source);
}

void writeStereoCalibration(const StereoCalibration& c, const std::filesystem::path& path, bool overwrite) {
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    if (!c.image_size.empty()) {
        fs << "image_width" << c.image_size.width;
        fs << "image_height" << c.image_size.height;
    }
    if (c.num_disparities > 0) fs << "num_disparities" << c.num_disparities;
    auto put = [&](const char* key, const cv::Mat& m) {
        if (!m.empty()) fs << key << m;
    };
    put("M1", c.M1);
    put("D1", c.D1);
    put("M2", c.M2);
    put("D2", c.D2);
    put("R", c.R);
    put("T", c.T);
    put("R1", c.R1);
    put("R2", c.R2);
    put("P1", c.P1);
    put("P2", c.P2);
    put("Q", c.Q);
    writeFileAtomically(path, fs.releaseAndGetString(), overwrite);
}

}  // namespace landsite
