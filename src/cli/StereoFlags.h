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

// The defaults of a command: one pair is accuracy first (SGBM with the left-right check), a stream
// speed first (BM, whose own disp12MaxDiff check stays, without the second matching the explicit
// check needs: docs/performance.md).
enum class StereoProfile { SinglePair, Stream };
void addStereoFlags(CLI::App* command, StereoFlags& flags, StereoProfile profile);

}  // namespace landsite::cli
