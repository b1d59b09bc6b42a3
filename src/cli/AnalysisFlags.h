#pragma once
// The analysis flags that analyze, render, view and capture share, so that each spells them alike.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/stereo/DisparityMatcher.h"

namespace landsite::cli {

struct AnalysisFlags {
    std::string grid = "30x30";
    std::string fit;  // empty: the library's default
    std::string up = "0,0,1";  // or "auto", or "sidecar"
    std::string criteria;      // empty: the library's default
    std::string max_kurtosis = "off";
    AnalysisOptions options;
    CLI::Option* disparity_noise = nullptr;  // set by addAnalysisFlags: was --disparity-noise given?

    // Turns the text flags into options and checks them (OptionsError names the flag).
    AnalysisOptions resolve() const;
    // --up sidecar: each data set's vertical comes from its `.up` file (io/VerticalFile.h).
    bool upFromSidecar() const { return up == "sidecar"; }
    // `options` with the vertical of `data_set`'s sidecar under --up sidecar (InputError when it
    // is missing or bad), else unchanged.
    AnalysisOptions forDataSet(AnalysisOptions options, const std::string& data_set) const;
    // For commands whose scenes have no sidecar (frames from a camera, the suite): OptionsError
    // under --up sidecar.
    void refuseSidecar(const std::string& command) const;
    // The same for scenes a matcher makes: its disparity noise (disparityNoisePx) unless
    // --disparity-noise was given.
    AnalysisOptions resolveFor(MatcherKind matcher) const;
};

void addAnalysisFlags(CLI::App* command, AnalysisFlags& flags);

// Numbers separated by commas or spaces; exactly `count` of them, or at least one when count is 0.
// Throws OptionsError naming `flag`.
std::vector<double> parseNumbers(const std::string& text, const std::string& flag, std::size_t count = 0);

// "AxB" (with `separators` between the two) -> (A, B): two whole numbers, each within [lo, hi],
// never wrapped. Throws OptionsError naming `flag` and the form (`form`, e.g. "ROWSxCOLS such as
// 30x30") with what was given.
std::pair<int, int> parseIntPair(const std::string& text, const std::string& flag, const std::string& separators,
                                 long long lo, long long hi, const std::string& form);

// "RxC" (also "R,C" or "R C") -> rows, cols, each 1 to kMaxGridSide; throws OptionsError naming `flag`.
std::pair<int, int> parseGrid(const std::string& text, const std::string& flag = "--grid");

}  // namespace landsite::cli
