#include <stdexcept>

#include <gtest/gtest.h>

#include "scene/scene_objects.h"

using namespace dovetail;

namespace {

Scene namedScene(std::vector<std::string> volumes, std::vector<std::string> meshes) {
    Scene scene;
    for (const std::string& name : volumes) scene.volumes.emplace_back().name = name;
    for (const std::string& name : meshes) scene.meshes.emplace_back().name = name;
    return scene;
}

TEST(ObjectIds, NewIdsComeAfterEveryIdInUse) {
    Scene scene = namedScene({"a", "b"}, {"c", "d"});
    scene.volumes[1].id = 9;
    scene.meshes[0].id = 4;
    assignObjectIds(scene);
    EXPECT_EQ(scene.volumes[0].id, 10u);
    EXPECT_EQ(scene.volumes[1].id, 9u);
    EXPECT_EQ(scene.meshes[0].id, 4u);
    EXPECT_EQ(scene.meshes[1].id, 11u);
    EXPECT_EQ(findMesh(scene, 11)->name, "d");
    EXPECT_EQ(findVolume(scene, 9)->name, "b");
    EXPECT_EQ(findMesh(scene, 9), nullptr);  // a volume's id
    EXPECT_EQ(findVolume(scene, 12), nullptr);
}

TEST(ObjectIds, ASharedIdIsRefusedNamingBoth) {
    Scene scene = namedScene({"a"}, {"b", "c"});
    scene.volumes[0].id = 3;
    scene.meshes[1].id = 3;
    try {
        assignObjectIds(scene);
        FAIL() << "accepted a shared id";
    } catch (const std::invalid_argument& error) {
        EXPECT_STREQ(error.what(), "meshes[1] and volumes[0] share the id 3");
    }
}

TEST(NameClashes, NamesEveryNameSharedWithinMeshesOrVolumes) {
    EXPECT_TRUE(nameClashes(namedScene({"ct", "mr"}, {"plate", "screw"})).empty());
    // A mesh and a volume may share a name: events say "mesh" or "volume".
    EXPECT_TRUE(nameClashes(namedScene({"plate"}, {"plate"})).empty());
    std::vector<std::string> clashes = nameClashes(namedScene({"ct", "ct"}, {"plate", "screw", "plate", "plate"}));
    ASSERT_EQ(clashes.size(), 2u);
    EXPECT_EQ(clashes[0], "volumes 0 and 1 are both named 'ct'");
    EXPECT_EQ(clashes[1], "meshes 0, 2 and 3 are all named 'plate'");
    EXPECT_EQ(meshesNamed(namedScene({}, {"plate", "screw", "plate"}), "plate"), (std::vector<size_t>{0, 2}));
}

}  // namespace
