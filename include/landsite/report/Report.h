#pragma once
// What `landsite analyze` tells a supervisor or a script: the JSON report (landsite.report/2,
// docs/report.md), the CSV of cells and the short human summary.
#include <string>

#include <nlohmann/json.hpp>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Scene.h"

namespace landsite {

struct ReportTiming {
    double load_ms = 0;
    double analyze_ms = 0;
};

inline constexpr const char* kReportFormat = "landsite.report/2";

nlohmann::json makeReport(const Scene& scene, const GridAnalysis& analysis,
                          const ReportTiming& timing, const std::string& scene_path);

// One line per cell, row-major, with a header line; empty fields where a cell has no plane.
std::string formatCellsCsv(const GridAnalysis& analysis);

// A few lines for a person: verdict counts, the top sites with their ground coordinates, timings.
std::string formatSummary(const Scene& scene, const GridAnalysis& analysis,
                          const ReportTiming& timing, const std::string& scene_path,
                          int top_sites = 3);

}  // namespace landsite
