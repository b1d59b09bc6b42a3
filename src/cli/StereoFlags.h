#pragma once
// The matcher flags that `stereo` and `capture` share, so that each spells them alike.
#include <string>

#include <CLI/CLI.hpp>

#include "landsite/stereo/StereoPipeline.h"

namespace landsite::cli {

struct StereoFlags {
    std::string matcher = "sgbm";
    std::string sgbm_mode = "hh";
    std::string reference = "right";
    bool no_pad = false;
    StereoOptions options;

    // Turns the text flags into options and checks them (OptionsError names the flag).
    StereoOptions resolve() const;
};

// `default_matcher` is "sgbm" for one pair (accuracy first) or "bm" for a stream (speed first).
void addStereoFlags(CLI::App* command, StereoFlags& flags, const std::string& default_matcher);

}  // namespace landsite::cli
