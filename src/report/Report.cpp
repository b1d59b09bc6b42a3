#include "landsite/report/Report.h"

#include <algorithm>
#include <charconv>
#include <initializer_list>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <sstream>

#include "landsite/core/Units.h"

namespace landsite {
namespace {

using nlohmann::json;

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// JSON has no NaN or infinity: a figure that is not finite is reported as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A cell of the report as JSON text indented by 2, each line after the first by `pad` more:
// the one place the cell's fields are named. The streamed report writes it straight from the
// cell (building a JSON tree of every cell and dumping it took 15 ms of the one-shot `analyze
// --json` for 900 cells); cellJson parses it. Keys in the order a JSON tree dumps them (sorted),
// numbers through the library's own shortest round-trip conversion, so the text is what the
// parsed tree dumps, byte for byte (Report.TheCellsWrittenDirectlyAreTheDumpedCellsByteForByte).
class CellText {
public:
    CellText(std::string& out, const char* pad) : out_(out), pad_(pad) {}

    void write(const CellResult& c) {
        const bool p = c.has_plane;
        out_ += '{';
        p ? vector("centroid", {c.centroid.x(), c.centroid.y(), c.centroid.z()}) : null("centroid");
        integer("col", c.col);
        p ? optional("kurtosis", c.kurtosis) : null("kurtosis");
        p ? number("max_residual_m", c.max_residual_m) : null("max_residual_m");
        p ? optional("neighbor_deg", c.neighbor_deg) : null("neighbor_deg");
        p ? vector("normal", {c.normal.x(), c.normal.y(), c.normal.z()}) : null("normal");
        p ? number("obstacle_height_m", c.obstacle_height_m) : null("obstacle_height_m");
        p ? boolean("obstruction", c.obstruction) : null("obstruction");
        integers("pixels", {c.pixels.x0, c.pixels.y0, c.pixels.x1, c.pixels.y1});
        integer("points", c.points);
        strings("reasons", reasonNames(c.reasons));
        p ? number("relief_m", c.relief_m) : null("relief_m");
        p ? number("rms_m", c.rms_m) : null("rms_m");
        p ? number("roughness_m", c.roughness_m) : null("roughness_m");
        integer("row", c.row);
        p ? vector("size_m", {c.size_m.x(), c.size_m.y()}) : null("size_m");
        p ? number("slope_deg", c.slope_deg) : null("slope_deg");
        p ? number("slope_sigma_deg", c.slope_sigma_deg) : null("slope_sigma_deg");
        p ? number("step_m", c.step_m) : null("step_m");
        string("verdict", toString(c.verdict));
        newline(0);
        out_ += '}';
        first_ = true;
    }

private:
    void newline(int depth) {
        out_ += '\n';
        out_ += pad_;
        out_.append(static_cast<std::size_t>(2 * depth), ' ');
    }
    // The comma after the member before, a new line, the key.
    void key(const char* name) {
        if (!first_) out_ += ',';
        first_ = false;
        newline(1);
        out_ += '"';
        out_ += name;
        out_ += "\": ";
    }
    void appendNumber(double v) {
        if (!std::isfinite(v)) {
            out_ += "null";
            return;
        }
        char text[64];
        out_.append(text, nlohmann::detail::to_chars(text, text + sizeof text, v));
    }
    void appendInteger(long long v) {
        char text[24];
        out_.append(text, std::to_chars(text, text + sizeof text, v).ptr);
    }
    // The names of verdicts and reasons are plain ASCII words: nothing to escape.
    void appendString(const std::string& v) {
        out_ += '"';
        out_ += v;
        out_ += '"';
    }
    // An array of `n` values, each written by append(k) on a line of its own; [] when empty.
    template <class Append>
    void array(const char* name, std::size_t n, Append append) {
        key(name);
        if (n == 0) {
            out_ += "[]";
            return;
        }
        out_ += '[';
        for (std::size_t k = 0; k < n; ++k) {
            if (k) out_ += ',';
            newline(2);
            append(k);
        }
        newline(1);
        out_ += ']';
    }
    void null(const char* name) {
        key(name);
        out_ += "null";
    }
    void number(const char* name, double v) {
        key(name);
        appendNumber(v);
    }
    void optional(const char* name, const std::optional<double>& v) { v ? number(name, *v) : null(name); }
    void integer(const char* name, long long v) {
        key(name);
        appendInteger(v);
    }
    void boolean(const char* name, bool v) {
        key(name);
        out_ += v ? "true" : "false";
    }
    void string(const char* name, const std::string& v) {
        key(name);
        appendString(v);
    }
    void vector(const char* name, std::initializer_list<double> values) {
        array(name, values.size(), [&](std::size_t k) { appendNumber(values.begin()[k]); });
    }
    void integers(const char* name, std::initializer_list<int> values) {
        array(name, values.size(), [&](std::size_t k) { appendInteger(values.begin()[k]); });
    }
    void strings(const char* name, const std::vector<std::string>& values) {
        array(name, values.size(), [&](std::size_t k) { appendString(values[k]); });
    }

    std::string& out_;
    const char* pad_;
    bool first_ = true;
};

json cellJson(const CellResult& c) {
    std::string text;
    CellText(text, "").write(c);
    return json::parse(text);
}

json frameJson(const GroundFrame& g) {
    if (!g.valid) return {{"valid", false}, {"inlier_cells", g.inlier_cells}, {"fitted_cells", g.fitted_cells}};
    return {{"valid", true},
            {"up", vec3(g.up)},
            {"camera_height_m", g.camera_height_m},
            {"camera_tilt_deg", g.camera_tilt_deg},
            {"origin", vec3(g.origin)},
            {"axis_u", vec3(g.axis_u)},
            {"axis_v", vec3(g.axis_v)},
            {"inlier_cells", g.inlier_cells},
            {"fitted_cells", g.fitted_cells}};
}

// The frame the sites stand on, and the scene's own ground plane with how far it leans from the
// vertical the slopes were judged against.
json groundJson(const GroundFrame& used, const GroundFrame& estimated) {
    json j = frameJson(used);
    j["estimated"] = frameJson(estimated);
    if (used.valid && estimated.valid)
        j["estimated"]["slope_deg"] =
            degrees(std::acos(std::clamp(std::abs(used.up.dot(estimated.up)), 0.0, 1.0)));
    return j;
}

// How many of the nearest miss's blocking cells each MapReason names.
std::map<std::string, std::size_t> blockingByReason(const NearestMiss& miss) {
    std::map<std::string, std::size_t> counts;
    for (const BlockingCell& c : miss.blocking)
        for (const std::string& name : mapReasonNames(c.reasons)) ++counts[name];
    return counts;
}

// How many map cells each MapReason blocks.
std::map<std::string, std::size_t> cellsByReason(const FootprintMap& f) {
    std::map<std::string, std::size_t> blocked;
    for (const std::uint8_t r : f.reasons)
        for (const std::string& name : mapReasonNames(r)) ++blocked[name];
    return blocked;
}

}  // namespace

namespace {

// "12 unknown, 3 uneven": the blocking cells counted by reason, most first.
std::string blockingCounts(const NearestMiss& miss) {
    const std::map<std::string, std::size_t> counts = blockingByReason(miss);
    std::vector<std::pair<std::size_t, std::string>> order;
    for (const auto& [name, count] : counts) order.emplace_back(count, name);
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    std::string text;
    for (const auto& [count, name] : order) text += (text.empty() ? "" : ", ") + std::to_string(count) + " " + name;
    return text;
}

std::string joined(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
    return text;
}

}  // namespace

std::string explainNoSite(const GridAnalysis& a) {
    const AnalysisOptions& o = a.options;
    if (o.criteria == Criteria::Thesis) return "no safe cell";
    const FootprintMap& f = a.footprints;
    if (!a.ground.valid) return "no ground plane found (too few cells with planes agree)";
    if (f.size() == 0 || !a.nearest_miss) return "no point falls on the ground map";
    const NearestMiss& miss = *a.nearest_miss;
    char text[400];
    switch (miss.failed) {
        case SiteTest::Room: {
            std::vector<std::pair<std::size_t, std::string>> order;
            for (const auto& [name, count] : cellsByReason(f)) order.emplace_back(count, name);
            std::sort(order.rbegin(), order.rend());
            std::string why;
            for (const auto& [count, name] : order) {
                if (!why.empty()) why += ", ";
                why += name + " " + std::to_string(static_cast<int>(std::lround(100.0 * count / f.size()))) + " %";
            }
            std::snprintf(text, sizeof text,
                          "the widest clear ground is %.2f m in radius, under the vehicle's %.2f m (map cells: %s)",
                          miss.clearance_m, o.vehicle_radius_m, why.c_str());
            std::string out = text;
            if (!miss.blocking.empty()) out += "; what stops the roomiest disc: " + blockingCounts(miss) + " map cells";
            return out;
        }
        case SiteTest::Margin:
            std::snprintf(text, sizeof text,
                          "every disc of %.2f m radius with clear ground has an obstruction within the margin (the "
                          "farthest %.2f m away, needs %.2f m)",
                          o.vehicle_radius_m, miss.obstacle_distance_m, o.vehicle_radius_m + o.margin_m);
            return text;
        case SiteTest::Confidence:
            std::snprintf(text, sizeof text,
                          "the best clear disc is safe with probability %.4f under the noise model (slope %.1f +- "
                          "%.1f deg), below --confidence %.4f",
                          miss.p_safe, miss.slope_deg, miss.slope_sigma_deg, o.confidence);
            return text;
        case SiteTest::OwnPlane:
            std::snprintf(text, sizeof text, "the best clear disc fails on its own plane: %s (%s map cells)",
                          joined(mapReasonNames(miss.own_plane_reasons)).c_str(), blockingCounts(miss).c_str());
            return text;
        case SiteTest::View:
            return "the best clear disc reaches past the edge of the view";
    }
    return "no site";
}

std::string formatJson(const nlohmann::json& value) {
    return value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string describeGround(const GridAnalysis& analysis) {
    const GroundFrame& g = analysis.ground;
    if (!g.valid) return "no plane found (too few cells with planes agree)";
    char line[200];
    std::snprintf(line, sizeof line, "camera %.2f m above it, tilted %.1f deg", g.camera_height_m, g.camera_tilt_deg);
    std::string out = line;
    if (analysis.elevation.points_used > 0) {
        std::snprintf(line, sizeof line, ", %d %% of the points on it",
                      static_cast<int>(std::lround(100.0 * analysis.ground_support)));
        out += line;
    }
    if (analysis.options.up_auto) out += " (vertical from the ground plane)";
    return out;
}

namespace {

std::string formatTime(std::int64_t timestamp) {
    const std::time_t t = static_cast<std::time_t>(timestamp);
    std::tm tm{};
    if (!gmtime_r(&t, &tm)) return std::to_string(timestamp);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
    return text;
}

// Why there is no site (null when there is one): the sentence, and the nearest miss with the test
// it fails and its blocking map cells counted by reason.
json noSiteJson(const GridAnalysis& analysis) {
    if (!analysis.sites.empty()) return nullptr;
    json j = {{"reason", explainNoSite(analysis)}};
    if (const auto& miss = analysis.nearest_miss) {
        j["nearest_miss"] = {{"failed_test", toString(miss->failed)},
                             {"ground", json::array({miss->ground.x(), miss->ground.y()})},
                             {"centroid", vec3(miss->centre)},
                             {"clearance_m", number(miss->clearance_m)},
                             {"obstacle_distance_m", number(miss->obstacle_distance_m)},
                             {"p_safe", number(miss->p_safe)},
                             {"slope_deg", number(miss->slope_deg)},
                             {"slope_sigma_deg", number(miss->slope_sigma_deg)},
                             {"blocking_cells", blockingByReason(*miss)}};
    }
    return j;
}

// Everything of the report but its cells, which are most of it (a 1000x1000 grid's cells take
// 3 GB as a JSON tree): writeReportJson streams them.
json reportWithoutCells(const Scene& scene, const GridAnalysis& analysis, const ReportTiming& timing,
                        const std::string& scene_path) {
    const AnalysisOptions& o = analysis.options;
    json sites = json::array();
    for (const LandingSite& s : analysis.sites)
        sites.push_back({{"rank", s.rank},
                         {"row", s.row},
                         {"col", s.col},
                         {"centroid", vec3(s.centroid)},
                         {"ground", json::array({s.ground.x(), s.ground.y()})},
                         {"radius_m", number(s.radius_m())},
                         {"clearance_m", number(s.clearance_m)},
                         {"obstacle_distance_m", number(s.obstacle_distance_m)},
                         {"distance_m", number(s.distance_m)},
                         {"slope_deg", number(s.slope_deg)},
                         {"roughness_m", number(s.roughness_m)},
                         {"score", number(s.score)},
                         {"p_safe", number(s.p_safe)},
                         {"slope_sigma_deg", number(s.slope_sigma_deg)},
                         {"deviation_m", number(s.deviation_m)},
                         {"deviation_sigma_m", number(s.deviation_sigma_m)},
                         {"unknown_share", number(s.unknown_share)},
                         {"reasons", s.reasons}});
    const ElevationMap& em = analysis.elevation;
    json elevation = {{"resolution_m", number(em.resolution_m)},
                      {"width", em.width},
                      {"height", em.height},
                      {"origin", json::array({em.origin.x(), em.origin.y()})},
                      {"points_used", em.points_used},
                      {"points_dropped", em.points_dropped},
                      {"focal_baseline_pxm", number(em.noise.focal_baseline_pxm)},
                      {"focal_baseline_source", em.noise.from_data ? "data" : em.noise.assumed ? "assumed" : "option"},
                      {"disparity_noise_px", number(em.noise.disparity_sigma_px)}};
    if (em.size() > 0) elevation["cells_by_reason"] = cellsByReason(analysis.footprints);
    return {
        {"format", kReportFormat},
        {"scene",
         {{"path", scene_path},
          {"points", scene.points.size()},
          {"width", scene.width()},
          {"height", scene.height()},
          {"timestamp", scene.timestamp}}},
        {"grid", {{"rows", o.rows}, {"cols", o.cols}}},
        {"criteria",
         {{"max_slope_deg", o.max_slope_deg},
          {"max_neighbor_deg", o.max_neighbor_deg},
          {"max_residual_m", o.max_residual_m},
          {"min_points", o.min_points},
          {"slope_confidence", o.slope_confidence},
          {"fit", toString(o.fit)},
          {"up", vec3(o.up)},
          {"up_auto", o.up_auto},
          {"name", toString(o.criteria)},
          {"max_step_m", o.max_step_m},
          {"max_kurtosis", number(o.max_kurtosis)},
          {"vehicle_radius_m", o.vehicle_radius_m},
          {"margin_m", o.margin_m},
          {"max_obstacle_m", o.max_obstacle_m},
          {"confidence", o.confidence},
          {"disparity_noise_px", o.disparity_noise_px}}},
        {"ground", groundJson(analysis.ground, analysis.estimated_ground)},
        {"vertical",
         {{"tilt_deg", number(analysis.ground.camera_tilt_deg)},
          {"support", number(analysis.ground_support)},
          {"source", o.up_auto ? "auto" : "given"},
          {"warnings", analysis.warnings}}},
        {"elevation_map", std::move(elevation)},
        {"timing_ms", {{"load", timing.load_ms}, {"analyze", timing.analyze_ms}}},
        {"counts",
         {{"safe", analysis.count(Verdict::Safe)},
          {"unsafe", analysis.count(Verdict::Unsafe)},
          {"unknown", analysis.count(Verdict::Unknown)}}},
        {"sites", std::move(sites)},
        {"no_site", noSiteJson(analysis)},
    };
}

}  // namespace

json makeReport(const Scene& scene, const GridAnalysis& analysis, const ReportTiming& timing,
                const std::string& scene_path) {
    json report = reportWithoutCells(scene, analysis, timing, scene_path);
    json cells = json::array();
    for (const CellResult& c : analysis.cells) cells.push_back(cellJson(c));
    report["cells"] = std::move(cells);
    return report;
}

void writeReportJson(std::ostream& out, const Scene& scene, const GridAnalysis& analysis,
                     const ReportTiming& timing, const std::string& scene_path) {
    const std::string rest = formatJson(reportWithoutCells(scene, analysis, timing, scene_path));
    // An object's keys are written in sorted order and "cells" sorts before every other key, so
    // the cells come first, each written on its own and indented to its depth, and the rest
    // follows as formatJson writes it: the text is formatJson(makeReport(...)) byte for byte.
    out << "{\n  \"cells\": [";
    std::string text;
    CellText cells(text, "    ");
    bool first = true;
    for (const CellResult& c : analysis.cells) {
        text += first ? "\n    " : ",\n    ";
        cells.write(c);
        first = false;
        // Out in pieces of about 64 KiB: a 1000 x 1000 grid's cells are gigabytes of text.
        if (text.size() > (64u << 10)) {
            out << text;
            text.clear();
        }
    }
    out << text << (first ? "]," : "\n  ],") << rest.substr(1);  // rest without its "{"
}

void writeCellsCsv(std::ostream& out, const GridAnalysis& analysis) {
    const std::streamsize precision = out.precision(9);
    out << "row,col,points,verdict,reasons,slope_deg,slope_sigma_deg,neighbor_deg,kurtosis,rms_m,"
           "max_residual_m,roughness_m,normal_x,normal_y,normal_z,centroid_x,centroid_y,centroid_z,size_x_m,size_y_m,"
           "relief_m,step_m,obstacle_height_m,obstruction\n";
    auto opt = [&](const std::optional<double>& v) {
        if (v && std::isfinite(*v)) out << *v;
    };
    for (const CellResult& c : analysis.cells) {
        out << c.row << ',' << c.col << ',' << c.points << ',' << toString(c.verdict) << ',';
        const auto names = reasonNames(c.reasons);
        for (std::size_t k = 0; k < names.size(); ++k) out << (k ? ";" : "") << names[k];
        out << ',';
        if (c.has_plane) {
            out << c.slope_deg << ',' << c.slope_sigma_deg << ',';
            opt(c.neighbor_deg);
            out << ',';
            opt(c.kurtosis);
            out << ',' << c.rms_m << ',' << c.max_residual_m << ',' << c.roughness_m << ',' << c.normal.x() << ',' << c.normal.y()
                << ',' << c.normal.z() << ',' << c.centroid.x() << ',' << c.centroid.y() << ','
                << c.centroid.z() << ',' << c.size_m.x() << ',' << c.size_m.y() << ',' << c.relief_m << ','
                << c.step_m << ',' << c.obstacle_height_m << ',' << (c.obstruction ? 1 : 0);
        } else {
            out << ",,,,,,,,,,,,,,,,,,";
        }
        out << '\n';
    }
    out.precision(precision);
}

std::string formatSummary(const Scene& scene, const GridAnalysis& analysis, const ReportTiming& timing,
                          const std::string& scene_path, int top_sites) {
    const AnalysisOptions& o = analysis.options;
    char line[256];
    std::string out;
    std::snprintf(line, sizeof line, "%s: %zu points, %dx%d image, taken %s\n", scene_path.c_str(),
                  scene.points.size(), scene.width(), scene.height(), formatTime(scene.timestamp).c_str());
    out += line;
    std::snprintf(line, sizeof line,
                  "grid %dx%d, %s fit, slope <= %.1f deg, neighbours <= %.1f deg, roughness <= %.3f m\n",
                  o.rows, o.cols, toString(o.fit), o.max_slope_deg, o.max_neighbor_deg, o.max_residual_m);
    out += line;
    std::snprintf(line, sizeof line, "cells: %d safe, %d unsafe, %d unknown\n", analysis.count(Verdict::Safe),
                  analysis.count(Verdict::Unsafe), analysis.count(Verdict::Unknown));
    out += line;
    out += "ground: " + describeGround(analysis) + "\n";
    for (const std::string& warning : analysis.warnings) out += "warning: " + warning + "\n";
    const int shown = std::min<int>(top_sites, static_cast<int>(analysis.sites.size()));
    if (shown == 0) {
        out += "no landing site: " + explainNoSite(analysis) + "\n";
    } else {
        out += "top landing sites (ground u, v from the point below the camera, metres):\n";
        for (int k = 0; k < shown; ++k) {
            const LandingSite& s = analysis.sites[k];
            std::snprintf(line, sizeof line,
                          "  %d. (%+.2f, %+.2f), %.2f m away, clear radius %.2f m, slope %.1f +- %.1f deg, "
                          "roughness %.3f m, p_safe %.4f, score %.3f\n",
                          s.rank, s.ground.x(), s.ground.y(), s.distance_m, s.clearance_m, s.slope_deg,
                          s.slope_sigma_deg, s.roughness_m, s.p_safe, s.score);
            out += line;
        }
    }
    std::snprintf(line, sizeof line, "load %.1f ms, analysis %.1f ms\n", timing.load_ms, timing.analyze_ms);
    out += line;
    return out;
}

}  // namespace landsite
