#pragma once
// Commands from their JSON form (Command::toJson): one registry of command
// types, chosen by the event's keys.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "edit/command.h"
#include "io/json_fields.h"

namespace dovetail {

class CommandRegistry {
public:
    // Builds the command an event describes, for `scene`; errors through `event.fail`.
    using Reader = std::function<std::unique_ptr<Command>(const JsonFields& event, const Scene& scene)>;
    struct Type {
        // The key naming the object ("mesh", "volume"), or "" for the scene's own
        // settings (camera, render).
        std::string object;
        // The keys of the change ("color", "lit"): an event with any of them,
        // and no others, is of this type.
        std::vector<std::string> keys;
        Reader read;
    };

    // Throws std::invalid_argument if one of its keys is already taken for its object.
    void add(Type type);

    // The command of one event (without "t"). Throws InputError naming `source`
    // ("session.jsonl: line 12") and the key: not an object, no change or
    // changes of two commands, an unknown key or object name, a name several
    // objects share, a bad value.
    std::unique_ptr<Command> fromJson(const nlohmann::json& event, const Scene& scene,
                                      const std::string& source) const;

    // Every command type edit/ defines (scene_commands.h).
    static const CommandRegistry& standard();

private:
    std::vector<Type> types_;
};

}  // namespace dovetail
