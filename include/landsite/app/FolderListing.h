#pragma once
// What the panel's file browser shows of a folder (there is no native file dialog to call on every
// desktop, and the thesis's was Windows' own): its sub-folders, then its data sets.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace landsite::app {

struct FolderEntry {
    std::string name;
    bool is_folder = false;
    std::uintmax_t size = 0;  // bytes, files only
};

// Sub-folders then files, each in case-insensitive name order, hidden (dot) entries left out;
// with `data_sets_only`, only files that io's isSceneFileName accepts (.ppm, .pcd, .ply). Entries that vanish or cannot be
// read while listing are skipped. Throws InputError when `folder` is not a readable folder.
std::vector<FolderEntry> listFolder(const std::filesystem::path& folder, bool data_sets_only);

// "812 B", "4.4 MB" (powers of 1000, as file managers show).
std::string formatSize(std::uintmax_t bytes);

}  // namespace landsite::app
