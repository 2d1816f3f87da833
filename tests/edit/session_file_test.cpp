// Session files read line by line: the header, events with non-decreasing t,
// a cut-short last line skipped with a warning, every other bad line an
// error naming its line number.
#include <string>

#include <gtest/gtest.h>

#include "io/input_error.h"
#include "io/session_file.h"

using namespace dovetail;

namespace {

const std::string kHeader = R"({"dovetail_session": 1, "scene": "scene.json", "scene_sha256": "ab12"})"
                            "\n";

std::string errorOf(const std::string& text) {
    try {
        parseSessionText(text, "s.jsonl", ".");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(SessionFile, ReadsTheHeaderAndEventsWithTheirLines) {
    SessionFile session = parseSessionText(kHeader + R"({"t": 0.5, "camera": {"eye": [0, 0, 9]}})" "\n"
                                                     R"({"t": 0.5, "mesh": "plate", "visible": false})" "\n"
                                                     R"({"t": 2, "render": {"slices": 8}})" "\n",
                                           "s.jsonl", "folder");
    EXPECT_EQ(session.header.scene, "scene.json");
    EXPECT_EQ(session.header.sceneSha256, "ab12");
    EXPECT_EQ(session.directory, "folder");
    ASSERT_EQ(session.events.size(), 3u);
    EXPECT_EQ(session.events[1].t, 0.5);
    EXPECT_EQ(session.events[1].line, 3);
    EXPECT_EQ(session.events[1].change, nlohmann::json::parse(R"({"mesh": "plate", "visible": false})"));
    EXPECT_FALSE(session.events[2].change.contains("t"));
    EXPECT_TRUE(session.warnings.empty());
}

TEST(SessionFile, WrittenLinesReadBackExactly) {
    SessionHeader header{"../scenes/a b.json", "0123", "2026-12-14T01:00:00Z"};
    nlohmann::json change = nlohmann::json::parse(R"({"mesh": "plate", "transform": [1, 0, 0, 0.1]})");
    double t = 1.0 / 3.0;  // needs all 17 digits to come back as the same double
    std::string text = sessionHeaderLine(header) + sessionEventLine(t, change) + sessionEventLine(t, {{"camera", 1}});
    SessionFile session = parseSessionText(text, "s.jsonl", ".");
    EXPECT_EQ(session.header.scene, header.scene);
    EXPECT_EQ(session.header.recorded, header.recorded);
    ASSERT_EQ(session.events.size(), 2u);
    EXPECT_EQ(session.events[0].t, t);
    EXPECT_EQ(session.events[0].change, change);
    EXPECT_EQ(text.substr(text.find('\n') + 1, 6), "{\"t\":0");  // t first, for readers
}

TEST(SessionFile, ACutShortLastLineIsSkippedWithAWarning) {
    SessionFile session = parseSessionText(kHeader + R"({"t": 1, "render": {"slices": 8}})" "\n"
                                                     R"({"t": 2, "render": {"sli)",
                                           "s.jsonl", ".");
    ASSERT_EQ(session.events.size(), 1u);
    ASSERT_EQ(session.warnings.size(), 1u);
    EXPECT_NE(session.warnings[0].find("s.jsonl: line 3"), std::string::npos) << session.warnings[0];
}

TEST(SessionFile, AWholeLastLineWithoutNewlineIsRead) {
    SessionFile session = parseSessionText(kHeader + R"({"t": 1, "render": {"slices": 8}})", "s.jsonl", ".");
    EXPECT_EQ(session.events.size(), 1u);
    EXPECT_TRUE(session.warnings.empty());
}

TEST(SessionFile, AMalformedLineBeforeTheLastIsAnErrorNamingIt) {
    EXPECT_EQ(errorOf(kHeader + "{\"t\": 1, \"render\": {\"sli\n" + R"({"t": 2, "render": {"slices": 8}})" "\n"),
              "s.jsonl: line 2: not a JSON object");
    // Cut short but followed by its newline: not a write cut short, an error.
    EXPECT_EQ(errorOf(kHeader + "{\"t\": 1, \"render\"\n"), "s.jsonl: line 2: not a JSON object");
    EXPECT_EQ(errorOf(kHeader + "\n" + R"({"t": 2, "render": {"slices": 8}})" "\n"), "s.jsonl: line 2: empty line");
}

TEST(SessionFile, TimesMustNotDecrease) {
    std::string error = errorOf(kHeader + R"({"t": 2, "render": {"slices": 8}})" "\n"
                                          R"({"t": 1.5, "render": {"slices": 9}})" "\n");
    EXPECT_NE(error.find("s.jsonl: line 3: t: goes back in time"), std::string::npos) << error;
    EXPECT_NE(errorOf(kHeader + R"({"t": -1, "render": {}})" "\n").find("line 2: t: expected a finite number"),
              std::string::npos);
    EXPECT_EQ(errorOf(kHeader + R"({"render": {}})" "\n"), "s.jsonl: line 2: t: missing (seconds since the start)");
    EXPECT_EQ(errorOf(kHeader + R"({"t": "1"})" "\n"), "s.jsonl: line 2: t: expected a number of seconds");
    EXPECT_EQ(errorOf(kHeader + R"({"t": 1})" "\n"), "s.jsonl: line 2: expected a change beside \"t\"");
}

TEST(SessionFile, TheHeaderIsChecked) {
    EXPECT_EQ(errorOf(""), "s.jsonl: line 1: empty file: expected the session header");
    EXPECT_EQ(errorOf(R"({"t": 1, "render": {}})" "\n"),
              "s.jsonl: line 1: expected the session header (\"dovetail_session\": 1)");
    EXPECT_EQ(errorOf(R"({"dovetail_session": 3, "scene": "a", "scene_sha256": "b"})" "\n"),
              "s.jsonl: line 1: dovetail_session: expected 1 to 2 (this version reads only those)");
    EXPECT_EQ(errorOf(R"({"dovetail_session": 2, "scene": "a", "scene_sha256": "b", "scene_json": 3})" "\n"),
              "s.jsonl: line 1: scene_json: expected an object (the scene as recording started)");
    EXPECT_EQ(errorOf(R"({"dovetail_session": 1, "scene_sha256": "b"})" "\n"),
              "s.jsonl: line 1: scene: expected a non-empty string");
    // A header cut short is not a truncated event: nothing can be replayed.
    EXPECT_EQ(errorOf(R"({"dovetail_session": 1, "sce)"), "s.jsonl: line 1: not a JSON object");
}

TEST(SessionFile, HashesTheFileBytes) {
    // SHA-256 of the empty string and of "abc" (FIPS 180-2, appendix B.1).
    std::string folder = ::testing::TempDir();
    std::string empty = folder + "/dovetail_empty.txt", abc = folder + "/dovetail_abc.txt";
    { std::FILE* f = std::fopen(empty.c_str(), "wb"); std::fclose(f); }
    { std::FILE* f = std::fopen(abc.c_str(), "wb"); std::fputs("abc", f); std::fclose(f); }
    EXPECT_EQ(fileSha256(empty), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(fileSha256(abc), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

}  // namespace
