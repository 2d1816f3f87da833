#include "ui/handle_settings.h"

namespace dovetail {
namespace {

AxisFrame chosenAxes(const Scene& scene, const Mesh& mesh, const HandleSettings& settings) {
    switch (settings.frame) {
        case FrameChoice::World: return worldFrame();
        case FrameChoice::MeshLocal: return meshLocalFrame(mesh.transform);
        case FrameChoice::VolumePatient:
            if (settings.volume < scene.volumes.size()) return patientFrame(scene.volumes[settings.volume]);
            return worldFrame();
    }
    return worldFrame();
}

}  // namespace

AxisFrame handleFrame(const Scene& scene, const Mesh& mesh, const HandleSettings& settings) {
    AxisFrame frame = chosenAxes(scene, mesh, settings);
    frame.origin = settings.typedPivot ? settings.pivot : meshCentre(mesh);
    return frame;
}

AxisFrame poseFrame(const Scene& scene, const HandleSettings& settings) {
    if (settings.frame == FrameChoice::VolumePatient && settings.volume < scene.volumes.size())
        return patientFrame(scene.volumes[settings.volume]);
    return worldFrame();
}

std::string poseFrameName(const Scene& scene, const HandleSettings& settings) {
    if (settings.frame == FrameChoice::VolumePatient && settings.volume < scene.volumes.size())
        return "patient (LPS) of '" + scene.volumes[settings.volume].name + "'";
    return "world";
}

}  // namespace dovetail
