#include "io/session_file.h"

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <openssl/evp.h>

#include "io/input_error.h"

namespace dovetail {
namespace {

std::string lineName(int line) { return "line " + std::to_string(line); }

SessionHeader readHeader(const nlohmann::json& value, const std::string& label) {
    auto fail = [&label](const std::string& field, const std::string& message) {
        throw InputError(label, lineName(1) + (field.empty() ? "" : ": " + field), message);
    };
    if (!value.is_object()) fail("", "expected the session header, an object with \"dovetail_session\"");
    if (!value.contains("dovetail_session")) fail("", "expected the session header (\"dovetail_session\": 1)");
    const nlohmann::json& version = value["dovetail_session"];
    if (!version.is_number_integer() || version.get<int64_t>() < 1 || version.get<int64_t>() > kSessionFormatVersion)
        fail("dovetail_session", "expected 1 to " + std::to_string(kSessionFormatVersion) + " (this version reads only those)");
    SessionHeader header;
    for (auto [key, target] : {std::pair{"scene", &header.scene}, std::pair{"scene_sha256", &header.sceneSha256}}) {
        if (!value.contains(key) || !value[key].is_string() || value[key].get<std::string>().empty())
            fail(key, "expected a non-empty string");
        *target = value[key].get<std::string>();
    }
    if (value.contains("recorded")) {
        if (!value["recorded"].is_string()) fail("recorded", "expected a string (an ISO 8601 time)");
        header.recorded = value["recorded"].get<std::string>();
    }
    if (value.contains("scene_json")) {
        // Its content is the scene reader's to check, when the session is replayed.
        if (!value["scene_json"].is_object()) fail("scene_json", "expected an object (the scene as recording started)");
        header.sceneJson = value["scene_json"];
    }
    return header;
}

SessionEvent readEvent(nlohmann::json value, int line, double previous, const std::string& label) {
    auto fail = [&](const std::string& field, const std::string& message) {
        throw InputError(label, lineName(line) + (field.empty() ? "" : ": " + field), message);
    };
    if (!value.is_object()) fail("", "expected an event object {\"t\": seconds, ...one change...}");
    if (!value.contains("t")) fail("t", "missing (seconds since the start)");
    if (!value["t"].is_number()) fail("t", "expected a number of seconds");
    SessionEvent event;
    event.t = value["t"].get<double>();
    event.line = line;
    if (!std::isfinite(event.t) || event.t < 0) fail("t", "expected a finite number of seconds, at least 0");
    if (event.t < previous)
        fail("t", "goes back in time (" + nlohmann::json(event.t).dump() + " after " + nlohmann::json(previous).dump() +
                      "): times must not decrease");
    value.erase("t");
    if (value.empty()) fail("", "expected a change beside \"t\"");
    event.change = std::move(value);
    return event;
}

}  // namespace

SessionFile parseSessionText(const std::string& text, const std::string& label, const std::string& directory) {
    SessionFile session;
    session.label = label;
    session.directory = directory;
    size_t begin = 0;
    int line = 0;
    double previous = 0.0;
    bool sawHeader = false;
    while (begin < text.size()) {
        size_t end = text.find('\n', begin);
        bool complete = end != std::string::npos;
        std::string content = text.substr(begin, complete ? end - begin : std::string::npos);
        begin = complete ? end + 1 : text.size();
        ++line;
        if (!content.empty() && content.back() == '\r') content.pop_back();
        nlohmann::json value = nlohmann::json::parse(content, nullptr, false);
        if (value.is_discarded()) {
            if (!complete && line > 1) {
                session.warnings.push_back(label + ": " + lineName(line) +
                                           ": the last line is cut short (no newline, not JSON): skipped");
                break;
            }
            throw InputError(label, lineName(line), content.empty() ? "empty line" : "not a JSON object");
        }
        if (!sawHeader) {
            session.header = readHeader(value, label);
            sawHeader = true;
            continue;
        }
        session.events.push_back(readEvent(std::move(value), line, previous, label));
        previous = session.events.back().t;
    }
    if (!sawHeader) throw InputError(label, lineName(1), "empty file: expected the session header");
    return session;
}

SessionFile readSessionFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the session file");
    std::stringstream text;
    text << in.rdbuf();
    std::string directory = std::filesystem::path(path).parent_path().string();
    return parseSessionText(text.str(), path, directory.empty() ? "." : directory);
}

std::string sessionHeaderLine(const SessionHeader& header) {
    nlohmann::json value = nlohmann::json::object();
    value["dovetail_session"] = kSessionFormatVersion;
    value["scene"] = header.scene;
    value["scene_sha256"] = header.sceneSha256;
    if (!header.recorded.empty()) value["recorded"] = header.recorded;
    if (!header.sceneJson.is_null()) value["scene_json"] = header.sceneJson;
    return value.dump() + "\n";
}

std::string sessionEventLine(double t, const nlohmann::json& change) {
    // "t" first, for people reading the file; the change's keys after it.
    std::string body = change.dump();
    std::string line = "{\"t\":" + nlohmann::json(t).dump();
    if (body.size() > 2) line += "," + body.substr(1);
    else line += "}";
    return line + "\n";
}

std::string fileSha256(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot read the file to hash it");
    std::stringstream bytes;
    bytes << in.rdbuf();
    return textSha256(bytes.str());
}

std::string textSha256(const std::string& bytes) {
    EVP_MD_CTX* context = EVP_MD_CTX_new();
    EVP_DigestInit_ex(context, EVP_sha256(), nullptr);
    EVP_DigestUpdate(context, bytes.data(), bytes.size());
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    EVP_DigestFinal_ex(context, digest, &length);
    EVP_MD_CTX_free(context);
    static const char* const kHex = "0123456789abcdef";
    std::string hex;
    for (unsigned int i = 0; i < length; ++i) {
        hex.push_back(kHex[digest[i] >> 4]);
        hex.push_back(kHex[digest[i] & 15]);
    }
    return hex;
}

std::string isoTimeNow() {
    std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

}  // namespace dovetail
