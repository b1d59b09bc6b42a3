#include "landsite/report/Report.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>

namespace landsite {
namespace {

using nlohmann::json;

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// JSON has no NaN or infinity: a figure that is not finite is reported as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json optionalNumber(const std::optional<double>& v) { return v ? number(*v) : json(nullptr); }

json cellJson(const CellResult& c) {
    json j = {{"row", c.row},
              {"col", c.col},
              {"points", c.points},
              {"verdict", toString(c.verdict)},
              {"reasons", reasonNames(c.reasons)},
              {"pixels", json::array({c.pixels.x0, c.pixels.y0, c.pixels.x1, c.pixels.y1})}};
    if (c.has_plane) {
        j["slope_deg"] = number(c.slope_deg);
        j["slope_sigma_deg"] = number(c.slope_sigma_deg);
        j["neighbor_deg"] = optionalNumber(c.neighbor_deg);
        j["kurtosis"] = optionalNumber(c.kurtosis);
        j["rms_m"] = number(c.rms_m);
        j["max_residual_m"] = number(c.max_residual_m);
        j["roughness_m"] = number(c.roughness_m);
        j["normal"] = vec3(c.normal);
        j["centroid"] = vec3(c.centroid);
        j["size_m"] = json::array({c.size_m.x(), c.size_m.y()});
    } else {
        for (const char* key : {"slope_deg", "slope_sigma_deg", "neighbor_deg", "kurtosis", "rms_m",
                                "max_residual_m", "roughness_m", "normal", "centroid", "size_m"})
            j[key] = nullptr;
    }
    return j;
}

std::string formatTime(std::int64_t timestamp) {
    const std::time_t t = static_cast<std::time_t>(timestamp);
    std::tm tm{};
    if (!gmtime_r(&t, &tm)) return std::to_string(timestamp);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
    return text;
}

}  // namespace

json makeReport(const Scene& scene, const GridAnalysis& analysis, const ReportTiming& timing,
                const std::string& scene_path) {
    const AnalysisOptions& o = analysis.options;
    json cells = json::array();
    for (const CellResult& c : analysis.cells) cells.push_back(cellJson(c));
    json sites = json::array();
    for (const LandingSite& s : analysis.sites)
        sites.push_back({{"rank", s.rank},
                         {"row", s.row},
                         {"col", s.col},
                         {"centroid", vec3(s.centroid)},
                         {"clearance_m", number(s.clearance_m)},
                         {"score", number(s.score)}});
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
          {"up", vec3(o.up)}}},
        {"timing_ms", {{"load", timing.load_ms}, {"analyze", timing.analyze_ms}}},
        {"counts",
         {{"safe", analysis.count(Verdict::Safe)},
          {"unsafe", analysis.count(Verdict::Unsafe)},
          {"unknown", analysis.count(Verdict::Unknown)}}},
        {"cells", std::move(cells)},
        {"sites", std::move(sites)},
    };
}

std::string formatCellsCsv(const GridAnalysis& analysis) {
    std::ostringstream out;
    out.precision(9);
    out << "row,col,points,verdict,reasons,slope_deg,slope_sigma_deg,neighbor_deg,kurtosis,rms_m,"
           "max_residual_m,roughness_m,normal_x,normal_y,normal_z,centroid_x,centroid_y,centroid_z,size_x_m,size_y_m\n";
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
                << c.centroid.z() << ',' << c.size_m.x() << ',' << c.size_m.y();
        } else {
            out << ",,,,,,,,,,,,,,";
        }
        out << '\n';
    }
    return out.str();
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
    const int shown = std::min<int>(top_sites, static_cast<int>(analysis.sites.size()));
    if (shown == 0) {
        out += "no landing site: no safe cell has safe neighbours all round\n";
    } else {
        out += "top landing sites (camera frame, metres):\n";
        for (int k = 0; k < shown; ++k) {
            const LandingSite& s = analysis.sites[k];
            const CellResult& c = analysis.cell(s.row, s.col);
            std::snprintf(line, sizeof line,
                          "  %d. cell (%d, %d) at (%+.3f, %+.3f, %.3f), clearance %.2f m, slope %.1f deg, "
                          "roughness %.3f m\n",
                          s.rank, s.row, s.col, s.centroid.x(), s.centroid.y(), s.centroid.z(), s.clearance_m,
                          c.slope_deg, c.roughness_m);
            out += line;
        }
    }
    std::snprintf(line, sizeof line, "load %.1f ms, analysis %.1f ms\n", timing.load_ms, timing.analyze_ms);
    out += line;
    return out;
}

}  // namespace landsite
