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
    std::string up = "0,0,1";  // or "auto"
    std::string criteria;      // empty: the library's default
    std::string max_kurtosis = "off";
    AnalysisOptions options;
    CLI::Option* disparity_noise = nullptr;  // set by addAnalysisFlags: was --disparity-noise given?

    // Turns the text flags into options and checks them (OptionsError names the flag).
    AnalysisOptions resolve() const;
    // The same for scenes a matcher makes: its disparity noise (disparityNoisePx) unless
    // --disparity-noise was given.
    AnalysisOptions resolveFor(MatcherKind matcher) const;
};

void addAnalysisFlags(CLI::App* command, AnalysisFlags& flags);

// Numbers separated by commas or spaces; exactly `count` of them, or at least one when count is 0.
// Throws OptionsError naming `flag`.
std::vector<double> parseNumbers(const std::string& text, const std::string& flag, std::size_t count = 0);

// "RxC" (also "R,C" or "R C") -> rows, cols; throws OptionsError naming `flag`.
std::pair<int, int> parseGrid(const std::string& text, const std::string& flag = "--grid");

}  // namespace landsite::cli
