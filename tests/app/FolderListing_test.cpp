#include "landsite/app/FolderListing.h"
#include "landsite/io/PointCloudFile.h"

#include <fstream>

#include <gtest/gtest.h>

#include "TestScene.h"
#include "landsite/core/Error.h"

namespace landsite::app {
namespace {

void touch(const std::filesystem::path& path, std::size_t bytes) {
    std::ofstream out(path, std::ios::binary);
    out << std::string(bytes, 'x');
}

std::vector<std::string> names(const std::vector<FolderEntry>& entries) {
    std::vector<std::string> out;
    for (const auto& e : entries) out.push_back(e.name);
    return out;
}

TEST(FolderListing, FoldersFirstThenDataSetsInNameOrder) {
    test::TempFolder folder;
    std::filesystem::create_directory(folder / "zeta");
    std::filesystem::create_directory(folder / "Alpha");
    std::filesystem::create_directory(folder / ".hidden");
    touch(folder / "b.ppm", 10);
    touch(folder / "A.PPM", 2500);
    touch(folder / "notes.txt", 3);
    touch(folder / ".secret.ppm", 3);

    const auto entries = listFolder(folder.path(), true);
    EXPECT_EQ(names(entries), (std::vector<std::string>{"Alpha", "zeta", "A.PPM", "b.ppm"}));
    EXPECT_TRUE(entries[0].is_folder);
    EXPECT_FALSE(entries[2].is_folder);
    EXPECT_EQ(entries[2].size, 2500u);
    EXPECT_EQ(names(listFolder(folder.path(), false)),
              (std::vector<std::string>{"Alpha", "zeta", "A.PPM", "b.ppm", "notes.txt"}));
}

TEST(FolderListing, AMissingFolderIsAnInputError) {
    test::TempFolder folder;
    EXPECT_THROW(listFolder(folder / "nope", true), InputError);
}

TEST(FolderListing, DataSetNamesAndSizes) {
    EXPECT_TRUE(isSceneFileName("x/1215000000.ppm"));
    EXPECT_TRUE(isSceneFileName("SCENE.Ppm"));
    EXPECT_TRUE(isSceneFileName("kinect.pcd"));
    EXPECT_TRUE(isSceneFileName("scan.PLY"));
    EXPECT_FALSE(isSceneFileName("scene.png"));
    EXPECT_FALSE(isSceneFileName("ppm"));
    EXPECT_EQ(formatSize(812), "812 B");
    EXPECT_EQ(formatSize(4390337), "4.4 MB");
    EXPECT_EQ(formatSize(11581554), "12 MB");
    EXPECT_EQ(formatSize(1500), "1.5 kB");
}

}  // namespace
}  // namespace landsite::app
