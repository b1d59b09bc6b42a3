#include "StereoFlags.h"

#include "landsite/core/Error.h"

namespace landsite::cli {

StereoOptions StereoFlags::resolve() const {
    StereoOptions o = options;
    try {
        o.matcher.kind = parseMatcherKind(matcher);
    } catch (const OptionsError& e) {
        throw OptionsError(std::string("--matcher: ") + e.what());
    }
    try {
        o.matcher.sgbm_mode = parseSgbmMode(sgbm_mode);
    } catch (const OptionsError& e) {
        throw OptionsError(std::string("--sgbm-mode: ") + e.what());
    }
    try {
        o.reference = parseReferenceView(reference);
    } catch (const OptionsError& e) {
        throw OptionsError(std::string("--reference: ") + e.what());
    }
    o.matcher.pad_border = !no_pad;
    o.check();
    return o;
}

void addStereoFlags(CLI::App* command, StereoFlags& f, StereoProfile profile) {
    MatcherOptions& m = f.options.matcher;
    f.matcher = profile == StereoProfile::Stream ? "bm" : "sgbm";
    if (profile == StereoProfile::Stream) m.lr_tolerance = -1;
    command->add_option("--matcher", f.matcher, "sgbm (semi-global) or bm (SAD block matching, eq. 14)")
        ->capture_default_str();
    command->add_option("--sgbm-mode", f.sgbm_mode, "SGBM paths: hh (8, most accurate), sgbm (5), 3way (fast), hh4")
        ->capture_default_str();
    command->add_option("--reference", f.reference, "view whose pixels the points keep: right (the thesis's) or left")
        ->capture_default_str();
    command->add_option("--max-depth", f.options.max_depth, "drop points farther than this, metres")
        ->capture_default_str();
    command->add_option("--num-disparities", m.num_disparities,
                        "search range, a multiple of 16; 0: the calibration's ndisp, else 64")
        ->capture_default_str();
    command->add_option("--min-disparity", m.min_disparity, "smallest disparity searched, pixels")->capture_default_str();
    command->add_option("--block", m.block_size, "odd block size; 0: 3 for SGBM, 11 for BM")->capture_default_str();
    command->add_option("--uniqueness", m.uniqueness_ratio, "percent margin of the best match; -1: 5 SGBM, 10 BM")
        ->capture_default_str();
    command->add_option("--texture", m.texture_threshold, "BM: least texture in a block")->capture_default_str();
    command->add_option("--speckle-window", m.speckle_window, "largest speckle removed, pixels; 0: off")
        ->capture_default_str();
    command->add_option("--speckle-range", m.speckle_range, "disparity step between speckles, pixels")
        ->capture_default_str();
    command->add_option("--lr-tolerance", m.lr_tolerance,
                        "left-right consistency check tolerance, pixels; negative: no check")
        ->capture_default_str();
    command->add_option("--plain-texture", m.plain_texture,
                        "drop disparities in plain areas: least RMS grey gradient (15 x 15) that counts as "
                        "texture; 0: off; -1: 1.5 SGBM, off BM")
        ->capture_default_str();
    command->add_option("--plain-reach", m.plain_reach,
                        "with --plain-texture: pixels a disparity may reach into a plain area")
        ->capture_default_str();
    command->add_flag("--no-pad", f.no_pad, "leave the border columns that OpenCV cannot search unmatched");
}

}  // namespace landsite::cli
