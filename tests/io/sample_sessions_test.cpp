// The four sample sessions of sample_data/sessions/ (make_sessions.py): each
// names its scene by the scene file's current hash (so `dovetail replay`
// plays them without --force), and the prosthesis fit's search ends where its
// scene places the plate, on the skull defect.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/json_fields.h"
#include "io/scene_values.h"
#include "io/session_file.h"

namespace dovetail {
namespace {

const std::string kSessions = std::string(DOVETAIL_SOURCE) + "/sample_data/sessions/";

TEST(SampleSessions, EachNamesItsSceneByTheScenesHash) {
    for (const char* name : {"prosthesis_fit", "scalpel_rehearsal", "fly_through", "liquid_in_glass"}) {
        SessionFile session = readSessionFile(kSessions + name + ".jsonl");
        EXPECT_TRUE(session.warnings.empty()) << name;
        const std::string scene = (std::filesystem::path(session.directory) / session.header.scene).string();
        EXPECT_EQ(session.header.sceneSha256, fileSha256(scene)) << name << ": run make_sessions.py again";
        EXPECT_GT(session.events.size(), 100u) << name;
    }
}

TEST(SampleSessions, ThePlateIsSearchedIntoTheScenesPlace) {
    SessionFile session = readSessionFile(kSessions + "prosthesis_fit.jsonl");
    const std::string scenePath = (std::filesystem::path(session.directory) / session.header.scene).string();
    std::ifstream in(scenePath);
    const nlohmann::json scene = nlohmann::json::parse(in);
    const nlohmann::json& plate = scene.at("meshes").at(0);
    ASSERT_EQ(plate.at("name"), "cranial plate");
    const glm::dmat4 placed = readTransform(JsonFields(plate.at("transform"), "meshes[0].transform", scenePath));
    const nlohmann::json* last = nullptr;
    const nlohmann::json* first = nullptr;
    for (const SessionEvent& event : session.events)
        if (event.change.value("mesh", "") == "cranial plate" && event.change.contains("transform")) {
            if (!first) first = &event.change;
            last = &event.change;
        }
    ASSERT_TRUE(last != nullptr);
    const nlohmann::json& matrix = last->at("transform");  // row-major
    // make_sessions.py writes translations to 6 decimals and rotations to 9.
    for (int row = 0; row < 3; ++row)
        for (int column = 0; column < 4; ++column)
            EXPECT_NEAR(matrix[row * 4 + column].get<double>(), placed[column][row], column == 3 ? 1e-6 : 1e-9)
                << "row " << row << ", column " << column;
    // Searched, not placed: the path starts off the head, more than 50 mm away.
    const nlohmann::json& start = first->at("transform");
    const glm::dvec3 from(start[3].get<double>(), start[7].get<double>(), start[11].get<double>());
    EXPECT_GT(glm::length(from - glm::dvec3(placed[3])), 50.0);
}

}  // namespace
}  // namespace dovetail
