#pragma once
// The Portable Float Map that Middlebury's ground truth comes in: "Pf" (one channel) or "PF"
// (three), "width height", a scale whose sign gives the byte order (negative: little-endian), then
// float32 rows from the BOTTOM of the image to the top.
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace landsite {

// Reads a PFM into a CV_32FC1 (Pf) or CV_32FC3 (PF) matrix with the top row first. Infinite values
// (Middlebury's "unknown") are kept as they are. Throws InputError naming the file and the fault.
cv::Mat readPfm(const std::filesystem::path& path);
cv::Mat parsePfm(const std::string& bytes, const std::string& name);

// The bytes of a little-endian PFM of a CV_32FC1 or CV_32FC3 matrix.
std::string formatPfm(const cv::Mat& image);

}  // namespace landsite
