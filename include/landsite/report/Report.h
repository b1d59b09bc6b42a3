#pragma once
// What `landsite analyze` tells a supervisor or a script: the JSON report (landsite.report/2,
// docs/report.md), the CSV of cells and the short human summary.
#include <ostream>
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

// The report as formatJson(makeReport(...)) writes it, byte for byte, but streamed: the cells are
// never held whole as JSON (a 1000x1000 grid's would take 3 GB), and each is written as text
// straight from the analysis, not through a JSON tree (a tenth of the one-shot command's time).
// makeReport's cells are that text parsed; a test holds the two reports to the same text.
void writeReportJson(std::ostream& out, const Scene& scene, const GridAnalysis& analysis,
                     const ReportTiming& timing, const std::string& scene_path);

// Every JSON file landsite writes, as text with a final newline, indented by 2. A string that is
// not UTF-8 (a file name in another encoding) has each byte that does not decode replaced by
// U+FFFD: the report is written, where nlohmann::json would throw (docs/report.md).
std::string formatJson(const nlohmann::json& value);

// One line per cell, row-major, with a header line; empty fields where a cell has no plane.
void writeCellsCsv(std::ostream& out, const GridAnalysis& analysis);

// The ground found, for a person: "camera 2.44 m above it, tilted 0.0 deg, 92 % of the points on
// it" (and " (vertical from the ground plane)" under --up auto), or "no plane found (...)".
std::string describeGround(const GridAnalysis& analysis);

// Why there is no landing site, for a person: what blocks the roomiest place of the footprint map
// ("every disc of 0.50 m radius with clear ground has an obstruction within the margin (...)"),
// or "no safe cell" under the thesis's criteria.
std::string explainNoSite(const GridAnalysis& analysis);

// A few lines for a person: verdict counts, the top sites with their ground coordinates, timings.
std::string formatSummary(const Scene& scene, const GridAnalysis& analysis,
                          const ReportTiming& timing, const std::string& scene_path,
                          int top_sites = 3);

}  // namespace landsite
