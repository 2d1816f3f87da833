// Truncated and bit-flipped copies of every kind of sample file, fed to every
// reader: each copy is either read or rejected with an InputError, never a
// crash, a hang or another exception. ./run test also runs this under
// AddressSanitizer and UndefinedBehaviorSanitizer (the build-sanitize tree).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "io/input_error.h"
#include "io/mesh_file.h"
#include "io/scene_file.h"
#include "io/stl_file.h"
#include "io/volume_file.h"
#include "scene/sample_meshes.h"

using namespace dovetail;
namespace fs = std::filesystem;

namespace {

fs::path workFolder() {
    static fs::path folder = [] {
        fs::path f = fs::temp_directory_path() / ("dovetail_corrupt_" + std::to_string(::getpid()));
        fs::create_directories(f);
        return f;
    }();
    return folder;
}

std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

void writeBytes(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The damaged copies of one file: truncations at several lengths, then
// copies with a few bits flipped (seeded, so every run tests the same ones).
std::vector<std::string> damagedCopies(const std::string& bytes, int flips) {
    std::vector<std::string> copies;
    for (double fraction : {0.0, 0.001, 0.1, 0.5, 0.9, 0.999})
        copies.push_back(bytes.substr(0, static_cast<size_t>(bytes.size() * fraction)));
    if (!bytes.empty()) copies.push_back(bytes.substr(0, bytes.size() - 1));
    std::mt19937 random(1234);
    for (int copy = 0; copy < flips && !bytes.empty(); ++copy) {
        std::string damaged = bytes;
        // Headers matter most: half the flips land in the first 1 KB.
        for (int bit = 0; bit < 1 + copy % 4; ++bit) {
            size_t limit = (copy % 2 == 0) ? std::min<size_t>(bytes.size(), 1024) : bytes.size();
            size_t at = std::uniform_int_distribution<size_t>(0, limit - 1)(random);
            damaged[at] = static_cast<char>(damaged[at] ^ (1 << std::uniform_int_distribution<int>(0, 7)(random)));
        }
        copies.push_back(damaged);
    }
    return copies;
}

// Reads `path` with `reader`; only success or InputError are acceptable.
template <typename Reader>
void expectReadOrRejected(const fs::path& path, Reader reader, const std::string& label) {
    try {
        reader(path.string());
    } catch (const InputError&) {
    } catch (const std::exception& error) {
        ADD_FAILURE() << label << ": " << typeid(error).name() << ": " << error.what();
    }
}

template <typename Reader>
void fuzzFile(const fs::path& source, const std::string& extension, Reader reader, int flips = 24) {
    if (!fs::exists(source)) GTEST_SKIP() << source << " is not installed (./run installs it)";
    std::string bytes = readBytes(source);
    std::vector<std::string> copies = damagedCopies(bytes, flips);
    for (size_t i = 0; i < copies.size(); ++i) {
        fs::path copy = workFolder() / ("copy" + std::to_string(i) + extension);
        writeBytes(copy, copies[i]);
        expectReadOrRejected(copy, reader, source.filename().string() + " copy " + std::to_string(i));
        fs::remove(copy);
    }
}

auto readVolume = [](const std::string& path) { readVolumeFile(path); };
auto readMesh = [](const std::string& path) { readMeshFile(path, 1.0); };

const fs::path kPydicom = "/usr/lib/python3/dist-packages/pydicom/data/test_files";
const fs::path kNibabel = "/usr/lib/python3/dist-packages/nibabel/tests/data";

}  // namespace

TEST(CorruptInput, DicomFiles) {
    for (const char* name : {"CT_small.dcm", "MR_small_RLE.dcm", "MR_small_jpeg_ls_lossless.dcm",
                             "MR_small_jp2klossless.dcm", "MR_small_bigendian.dcm", "JPEG-lossy.dcm"})
        fuzzFile(kPydicom / name, ".dcm", readVolume, 8);
    fuzzFile(kNibabel / "0.dcm", ".dcm", readVolume, 8);  // a Siemens mosaic, with its private tags
}

TEST(CorruptInput, NiftiFiles) {
    fuzzFile(kNibabel / "anatomical.nii", ".nii", readVolume);
    fuzzFile(kNibabel / "standard.nii.gz", ".nii.gz", readVolume);
    // NIfTI-2, uncompressed so that the flips land in its header.
    fs::path nifti2 = workFolder() / "example_nifti2.nii";
    std::string command = "gzip -dc " + (kNibabel / "example_nifti2.nii.gz").string() + " > " + nifti2.string();
    if (fs::exists(kNibabel / "example_nifti2.nii.gz")) {
        ASSERT_EQ(std::system(command.c_str()), 0);
    }
    fuzzFile(nifti2, ".nii", readVolume);
    fuzzFile(kNibabel / "test.mgz", ".mgz", readVolume);  // FreeSurfer's MGZ: refused, however damaged
}

TEST(CorruptInput, RawSidecars) {
    fs::path folder = workFolder();
    writeBytes(folder / "volume.raw", std::string(2 * 3 * 4 * 2, '\1'));
    writeBytes(folder / "volume.json",
               R"({"raw": "volume.raw", "dims": [2, 3, 4], "type": "int16", "spacing": [1, 1, 2], "endianness": "big"})");
    fuzzFile(folder / "volume.json", ".json", readVolume, 40);
}

TEST(CorruptInput, ImagesAndStacks) {
    fs::path folder = workFolder() / "stack_source";
    fs::create_directories(folder);
    cv::Mat slice(16, 12, CV_16U, cv::Scalar(1234));
    cv::imwrite((folder / "slice.png").string(), slice);
    cv::imwrite((folder / "slice.tif").string(), slice);
    fuzzFile(folder / "slice.png", ".png", [](const std::string& path) { readImageStack(path, {}); });
    fuzzFile(folder / "slice.tif", ".tif", readVolume);
}

TEST(CorruptInput, InvesaliusProjects) {
    fs::path folder = workFolder() / "inv3_source";
    fs::create_directories(folder / "p");
    std::ofstream(folder / "p" / "main.plist")
        << "<plist><dict><key>matrix</key><dict><key>dtype</key><string>int16</string><key>filename</key>"
           "<string>matrix.dat</string><key>shape</key><array><integer>2</integer><integer>3</integer>"
           "<integer>4</integer></array></dict><key>spacing</key><array><real>1</real><real>1</real>"
           "<real>2</real></array></dict></plist>";
    writeBytes(folder / "p" / "matrix.dat", std::string(2 * 3 * 4 * 2, '\2'));
    std::string command = "tar czf " + (folder / "p.inv3").string() + " -C " + folder.string() + " p";
    ASSERT_EQ(std::system(command.c_str()), 0);
    fuzzFile(folder / "p.inv3", ".inv3", readVolume, 40);
}

TEST(CorruptInput, MeshFiles) {
    fs::path folder = workFolder() / "mesh_source";
    fs::create_directories(folder);
    writeStlFile(scalpel(), (folder / "scalpel.stl").string());
    fuzzFile(folder / "scalpel.stl", ".stl", readMesh);
    std::ofstream(folder / "quad.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";
    fuzzFile(folder / "quad.obj", ".obj", readMesh);
    std::ofstream(folder / "quad.off") << "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
    fuzzFile(folder / "quad.off", ".off", readMesh);
    std::ofstream(folder / "tri.gltf")
        << R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "translation": [1, 0, 0]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "max": [1, 1, 0], "min": [0, 0, 0]}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
    fuzzFile(folder / "tri.gltf", ".gltf", readMesh);
}

TEST(CorruptInput, SceneFiles) {
    fs::path scene = fs::path(DOVETAIL_SOURCE) / "tests/scenes/depth_cycle.json";
    fuzzFile(scene, ".json", [](const std::string& path) { loadSceneFile(path); }, 60);
}
