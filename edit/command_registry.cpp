#include "edit/command_registry.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "edit/plan_commands.h"
#include "edit/scene_commands.h"

namespace dovetail {
namespace {

std::string quotedList(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "'" : ", '") + name + "'";
    return text;
}

}  // namespace

void CommandRegistry::add(Type type) {
    for (const Type& known : types_)
        for (const std::string& key : type.keys)
            if (known.object == type.object &&
                std::find(known.keys.begin(), known.keys.end(), key) != known.keys.end())
                throw std::invalid_argument("command key '" + key + "' is already taken for '" + type.object + "'");
    types_.push_back(std::move(type));
}

std::unique_ptr<Command> CommandRegistry::fromJson(const nlohmann::json& event, const Scene& scene,
                                                   const std::string& source) const {
    JsonFields fields(event, "", source);
    if (!event.is_object()) fields.fail("expected an object (one change)");
    std::set<std::string> objectKeys;
    for (const Type& type : types_)
        if (!type.object.empty()) objectKeys.insert(type.object);
    std::string object;
    for (const std::string& key : objectKeys) {
        if (!event.contains(key)) continue;
        if (!object.empty()) fields.fail("expected one of '" + object + "' and '" + key + "', not both");
        object = key;
    }
    std::vector<std::string> allowed;
    for (const Type& type : types_)
        if (type.object == object) allowed.insert(allowed.end(), type.keys.begin(), type.keys.end());
    const Type* chosen = nullptr;
    std::string firstKey;
    for (const auto& [key, unused] : event.items()) {
        if (key == object) continue;
        auto owns = [&key](const Type& type) {
            return std::find(type.keys.begin(), type.keys.end(), key) != type.keys.end();
        };
        auto type = std::find_if(types_.begin(), types_.end(),
                                 [&](const Type& t) { return t.object == object && owns(t); });
        if (type == types_.end()) {
            std::string objects = quotedList({objectKeys.begin(), objectKeys.end()});
            fields.child(key.c_str()).fail("unknown key (expected one of: " + quotedList(allowed) +
                                           (object.empty() ? ", or an object: " + objects : "") + ")");
        }
        if (chosen && chosen != &*type)
            fields.child(key.c_str()).fail("'" + firstKey + "' and '" + key +
                                           "' are changes of two commands: one change per event");
        if (!chosen) firstKey = key;
        chosen = &*type;
    }
    if (!chosen) fields.fail("expected a change: one of " + quotedList(allowed));
    return chosen->read(fields, scene);
}

const CommandRegistry& CommandRegistry::standard() {
    static const CommandRegistry registry = [] {
        CommandRegistry r;
        addSceneCommands(r);
        addPlanCommands(r);
        return r;
    }();
    return registry;
}

}  // namespace dovetail
