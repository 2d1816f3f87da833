// NIfTI-1 and NIfTI-2 through niftilib's NIfTI-2 library (which reads both):
// .nii and .nii.gz, the world affine from the sform, else the qform, else the
// voxel sizes; turned from NIfTI's RAS to the LPS patient coordinates DICOM
// uses, so both kinds of study line up.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>

#include <nifti2_io.h>

#include "io/input_error.h"
#include "io/nifti_header.h"
#include "io/rescale.h"
#include "io/volume_file.h"

namespace dovetail {
namespace {

struct ImageDeleter {
    void operator()(nifti_image* image) const { nifti_image_free(image); }
};

bool scalarTypeOf(int datatype, ScalarType& type) {
    switch (datatype) {
        case DT_UINT8: type = ScalarType::UInt8; return true;
        case DT_INT8: type = ScalarType::Int8; return true;
        case DT_UINT16: type = ScalarType::UInt16; return true;
        case DT_INT16: type = ScalarType::Int16; return true;
        case DT_UINT32: type = ScalarType::UInt32; return true;
        case DT_INT32: type = ScalarType::Int32; return true;
        case DT_FLOAT32: type = ScalarType::Float32; return true;
        case DT_FLOAT64: type = ScalarType::Float64; return true;
        default: return false;
    }
}

}  // namespace

VolumeReadResult readNiftiVolume(const std::string& path) {
    nifti_set_debug_level(0);  // errors are reported here, not printed by the library
    checkNiftiHeader(path);     // what niftilib would refuse without naming the field
    // The header first: nothing is allocated for the voxels until it is checked.
    std::unique_ptr<nifti_image, ImageDeleter> image(nifti_image_read(path.c_str(), 0));
    if (!image) throw InputError(path, "header", "not a readable NIfTI file (truncated or corrupt header)");
    VolumeReadResult result;
    result.format = "nifti";
    Volume& volume = result.volume;
    ScalarType type;
    if (!scalarTypeOf(image->datatype, type))
        throw InputError(path, "datatype", std::string("unsupported type ") + nifti_datatype_string(image->datatype));
    glm::dvec3 dims(image->nx, image->ny, std::max<int64_t>(image->nz, 1));
    checkDimensions(path, "dim", dims);
    if (image->nt > 1 || image->nu > 1)
        result.warnings.push_back("4D or 5D image: the first volume of " + std::to_string(image->nt) + " is used");
    volume.dims = glm::ivec3(dims);
    size_t count = static_cast<size_t>(volume.dims.x) * volume.dims.y * volume.dims.z;
    std::string extension = std::filesystem::path(path).extension().string();
    if (extension == ".nii") {
        std::error_code error;
        uintmax_t size = std::filesystem::file_size(path, error);
        double needed = double(image->iname_offset) + double(image->nvox) * image->nbyper;
        if (!error && double(size) < needed)
            throw InputError(path, "data", "truncated: " + std::to_string(size) + " bytes, the header needs " +
                                               std::to_string(static_cast<uint64_t>(needed)));
    }
    if (nifti_image_load(image.get()) != 0 || !image->data)
        throw InputError(path, "data", "cannot read the voxels (truncated or corrupt)");
    volume.voxels.allocate(type, count);
    std::memcpy(volume.voxels.bytes(), image->data, count * scalarSize(type));
    if (type == ScalarType::Float32 || type == ScalarType::Float64)
        for (size_t i = 0; i < count; ++i)
            if (!std::isfinite(volume.voxels.at(i)))
                throw InputError(path, "voxel " + std::to_string(i), "not a finite number");

    nifti_dmat44 m;
    if (image->sform_code > 0) m = image->sto_xyz;
    else if (image->qform_code > 0) m = image->qto_xyz;
    else {
        std::memset(&m, 0, sizeof(m));
        m.m[0][0] = image->dx > 0 ? image->dx : 1;
        m.m[1][1] = image->dy > 0 ? image->dy : 1;
        m.m[2][2] = image->dz > 0 ? image->dz : 1;
        m.m[3][3] = 1;
        result.warnings.push_back("no sform or qform: voxel sizes only, origin at the first voxel");
    }
    // niftilib takes the matrices as written: a NaN in the header would place the volume nowhere.
    for (int row = 0; row < 3; ++row)
        for (int column = 0; column < 4; ++column)
            if (!std::isfinite(m.m[row][column]))
                throw InputError(path,
                                 image->sform_code > 0   ? std::string("srow_") + "xyz"[row]
                                 : image->qform_code > 0 ? "quatern_b..d, qoffset_x..z or pixdim"
                                                         : "pixdim",
                                 "not a finite number");
    glm::dmat4 affine(1.0);
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) affine[column][row] = m.m[row][column];
    // RAS to LPS: x and y change sign.
    glm::dmat4 rasToLps(1.0);
    rasToLps[0][0] = rasToLps[1][1] = -1.0;
    volume.indexToLocal = rasToLps * affine;
    if (std::abs(glm::determinant(volume.indexToLocal)) < 1e-12)
        throw InputError(path, image->sform_code > 0 ? "srow" : "pixdim", "singular voxel-to-world matrix");
    if (image->scl_slope != 0 && std::isfinite(image->scl_slope) && std::isfinite(image->scl_inter))
        applyRescale(volume, image->scl_slope, image->scl_inter);
    if (image->cal_max > image->cal_min) {
        volume.windowCenter = 0.5 * (image->cal_max + image->cal_min);
        volume.windowWidth = image->cal_max - image->cal_min;
    }
    return result;
}

}  // namespace dovetail
