#pragma once
// The evaluate command's parts: its flags (EvaluateCommand.cpp), the suite's run with its table and
// JSON (EvaluateSuite.cpp), and the thesis's Table 7 (EvaluateTable7.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "AnalysisFlags.h"
#include "StereoFlags.h"
#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/evaluation/EvaluationSuite.h"
#include "landsite/stereo/StereoPipeline.h"

namespace landsite::cli {

struct EvaluateArgs {
    int seeds = 10;
    std::uint64_t first_seed = 1;
    std::string scenes = "obstacles,pallet,holes,sloped,tilted";
    std::string heights = "2.44,3.2,4.0";
    bool table7 = false;
    std::string truth_surface = "ground";
    int failures = 20;
    std::string json_out;
    std::string only;          // --cases: only the cases whose name holds this
    std::string write_scenes;  // --write-scenes: a folder for each case's data set
    bool force = false;
    bool verbose = false;
    AnalysisFlags analysis;
    StereoFlags stereo;
};

inline constexpr const char* kHeightsFlag = "--heights (heights in metres such as 2.44,3.2,4.0)";

// --scenes: a comma list of family names, or all.
std::vector<SuiteFamily> parseFamilies(const std::string& text);
// `text` into the file at `path` (never replacing one without `force`), or stdout for "-".
void writeText(const std::string& path, const std::string& text, bool force);

// Scores the suite, then prints its table (unless the JSON goes to stdout) and writes its JSON.
void runSuite(const EvaluateArgs& a, const AnalysisOptions& base, const StereoOptions& stereo);
// Measures Table 7 at the first of --heights, then prints and writes it as runSuite does.
void runTable7(const EvaluateArgs& a, const AnalysisOptions& base, const StereoOptions& stereo);

}  // namespace landsite::cli
