#pragma once
// Finding a scene's volumes and meshes by id and by name, giving them ids,
// and checking that their names can identify them (session files name objects).
#include <string>
#include <vector>

#include "scene/scene.h"

namespace dovetail {

// Gives every volume and mesh without an id (kNoObjectId) one above every id
// in use, volumes first, each in list order. Throws std::invalid_argument
// naming both objects when two share an id.
void assignObjectIds(Scene& scene);

// nullptr when no object has the id.
Mesh* findMesh(Scene& scene, ObjectId id);
const Mesh* findMesh(const Scene& scene, ObjectId id);
Volume* findVolume(Scene& scene, ObjectId id);
const Volume* findVolume(const Scene& scene, ObjectId id);

// The indices of the meshes (volumes) called `name`: one, when names are unique.
std::vector<size_t> meshesNamed(const Scene& scene, const std::string& name);
std::vector<size_t> volumesNamed(const Scene& scene, const std::string& name);

// One message per name that two or more meshes, or two or more volumes, share
// ("meshes 0 and 2 are both named 'plate'"); empty when every object can be
// named unambiguously. A mesh and a volume may share a name (events say which).
std::vector<std::string> nameClashes(const Scene& scene);

}  // namespace dovetail
