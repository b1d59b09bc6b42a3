#include "landsite/app/FolderListing.h"

#include "landsite/io/PointCloudFile.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <system_error>

#include "landsite/core/Error.h"

namespace landsite::app {

namespace {

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

}  // namespace

std::vector<FolderEntry> listFolder(const std::filesystem::path& folder, bool data_sets_only) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
    if (ec) throw InputError(folder.string() + ": cannot list the folder: " + ec.message());
    std::vector<FolderEntry> entries;
    for (const fs::directory_iterator end; it != end; it.increment(ec)) {
        if (ec) break;
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code entry_ec;
        const bool is_folder = it->is_directory(entry_ec);
        if (entry_ec) continue;
        if (!is_folder) {
            if (!it->is_regular_file(entry_ec) || entry_ec) continue;
            if (data_sets_only && !isSceneFileName(it->path())) continue;
        }
        FolderEntry entry{name, is_folder, 0};
        if (!is_folder) {
            entry.size = it->file_size(entry_ec);
            if (entry_ec) entry.size = 0;
        }
        entries.push_back(std::move(entry));
    }
    std::sort(entries.begin(), entries.end(), [](const FolderEntry& a, const FolderEntry& b) {
        if (a.is_folder != b.is_folder) return a.is_folder;
        const std::string la = lower(a.name), lb = lower(b.name);
        return la != lb ? la < lb : a.name < b.name;
    });
    return entries;
}

std::string formatSize(std::uintmax_t bytes) {
    char text[32];
    if (bytes < 1000) {
        std::snprintf(text, sizeof text, "%ju B", bytes);
    } else {
        const char* units[] = {"kB", "MB", "GB", "TB"};
        double value = static_cast<double>(bytes) / 1000.0;
        int unit = 0;
        while (value >= 1000.0 && unit < 3) {
            value /= 1000.0;
            ++unit;
        }
        std::snprintf(text, sizeof text, value < 10 ? "%.1f %s" : "%.0f %s", value, units[unit]);
    }
    return text;
}

}  // namespace landsite::app
