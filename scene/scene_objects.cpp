#include "scene/scene_objects.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace dovetail {
namespace {

template <typename Object>
auto* findById(std::vector<Object>& objects, ObjectId id) {
    auto found = std::find_if(objects.begin(), objects.end(), [id](const Object& o) { return o.id == id; });
    return found == objects.end() ? nullptr : &*found;
}

template <typename Object>
std::vector<size_t> indicesNamed(const std::vector<Object>& objects, const std::string& name) {
    std::vector<size_t> indices;
    for (size_t i = 0; i < objects.size(); ++i)
        if (objects[i].name == name) indices.push_back(i);
    return indices;
}

std::string listOfIndices(const std::vector<size_t>& indices) {
    std::string text;
    for (size_t k = 0; k < indices.size(); ++k) {
        if (k > 0) text += k + 1 == indices.size() ? " and " : ", ";
        text += std::to_string(indices[k]);
    }
    return text;
}

template <typename Object>
void addClashes(const std::vector<Object>& objects, const char* plural, std::vector<std::string>& messages) {
    std::map<std::string, std::vector<size_t>> byName;
    for (size_t i = 0; i < objects.size(); ++i) byName[objects[i].name].push_back(i);
    for (const auto& [name, indices] : byName)
        if (indices.size() > 1)
            messages.push_back(std::string(plural) + " " + listOfIndices(indices) + " are " +
                               (indices.size() == 2 ? "both" : "all") + " named '" + name + "'");
}

}  // namespace

void assignObjectIds(Scene& scene) {
    std::map<ObjectId, std::string> owners;
    ObjectId largest = kNoObjectId;
    auto claim = [&](ObjectId id, const std::string& owner) {
        if (id == kNoObjectId) return;
        auto [existing, fresh] = owners.emplace(id, owner);
        if (!fresh)
            throw std::invalid_argument(owner + " and " + existing->second + " share the id " + std::to_string(id));
        largest = std::max(largest, id);
    };
    for (size_t i = 0; i < scene.volumes.size(); ++i) claim(scene.volumes[i].id, "volumes[" + std::to_string(i) + "]");
    for (size_t i = 0; i < scene.meshes.size(); ++i) claim(scene.meshes[i].id, "meshes[" + std::to_string(i) + "]");
    for (Volume& volume : scene.volumes)
        if (volume.id == kNoObjectId) volume.id = ++largest;
    for (Mesh& mesh : scene.meshes)
        if (mesh.id == kNoObjectId) mesh.id = ++largest;
}

Mesh* findMesh(Scene& scene, ObjectId id) { return findById(scene.meshes, id); }
const Mesh* findMesh(const Scene& scene, ObjectId id) { return findMesh(const_cast<Scene&>(scene), id); }
Volume* findVolume(Scene& scene, ObjectId id) { return findById(scene.volumes, id); }
const Volume* findVolume(const Scene& scene, ObjectId id) { return findVolume(const_cast<Scene&>(scene), id); }

std::vector<size_t> meshesNamed(const Scene& scene, const std::string& name) {
    return indicesNamed(scene.meshes, name);
}
std::vector<size_t> volumesNamed(const Scene& scene, const std::string& name) {
    return indicesNamed(scene.volumes, name);
}

std::vector<std::string> nameClashes(const Scene& scene) {
    std::vector<std::string> messages;
    addClashes(scene.volumes, "volumes", messages);
    addClashes(scene.meshes, "meshes", messages);
    return messages;
}

}  // namespace dovetail
