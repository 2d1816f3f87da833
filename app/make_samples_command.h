#pragma once
#include <string>
#include <vector>

namespace dovetail {
// `dovetail make-samples [FOLDER] [--mri MRI.nii.gz]`: writes the synthetic
// meshes (and, given the MRI, a vessel volume registered to it) the sample
// scenes use. Returns the exit code.
int runMakeSamplesCommand(const std::vector<std::string>& arguments);
}  // namespace dovetail
