// Load times of the volume readers (docs/performance.md):
//   volume_load_benchmark PATH...            median of 3 reads of each path
//   volume_load_benchmark --make-series DIR N writes an N-slice 512x512 int16
//                                            CT series to DIR first
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <gdcmImageWriter.h>
#include <gdcmTrace.h>
#include <gdcmReader.h>
#include <gdcmWriter.h>
#include <gdcmUIDGenerator.h>

#include "io/volume_file.h"

namespace {

void makeSeries(const std::string& folder, int slices) {
    gdcm::Trace::SetWarning(false);
    std::filesystem::create_directories(folder);
    gdcm::UIDGenerator uids;
    std::string study = uids.Generate(), series = uids.Generate();
    std::vector<int16_t> pixels(512 * 512);
    for (int k = 0; k < slices; ++k) {
        for (int i = 0; i < 512 * 512; ++i) pixels[i] = static_cast<int16_t>((i % 512 + k) % 2000 - 1000);
        gdcm::ImageWriter writer;
        gdcm::Image& image = writer.GetImage();
        image.SetNumberOfDimensions(2);
        image.SetDimension(0, 512);
        image.SetDimension(1, 512);
        image.SetPixelFormat(gdcm::PixelFormat::INT16);
        image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
        double origin[3] = {-128.0, -128.0, 0.7 * k};
        image.SetOrigin(origin);
        double spacing[3] = {0.5, 0.5, 0.7};
        image.SetSpacing(spacing);
        gdcm::DataElement data(gdcm::Tag(0x7fe0, 0x0010));
        data.SetByteValue(reinterpret_cast<const char*>(pixels.data()), static_cast<uint32_t>(pixels.size() * 2));
        image.SetDataElement(data);
        gdcm::DataSet& set = writer.GetFile().GetDataSet();
        auto put = [&](uint16_t group, uint16_t element, const std::string& value, const char* vr) {
            gdcm::DataElement e(gdcm::Tag(group, element));
            e.SetVR(gdcm::VR::GetVRType(vr));
            e.SetByteValue(value.c_str(), static_cast<uint32_t>(value.size()));
            set.Replace(e);
        };
        put(0x0020, 0x000d, study, "UI");
        put(0x0020, 0x000e, series, "UI");
        put(0x0008, 0x0060, "CT", "CS");
        put(0x0008, 0x0016, "1.2.840.10008.5.1.4.1.1.2", "UI");  // CT Image Storage keeps the geometry
        char position[64];
        std::snprintf(position, sizeof(position), "-128\\-128\\%.1f", 0.7 * k);
        put(0x0020, 0x0032, position, "DS");
        put(0x0020, 0x0037, "1\\0\\0\\0\\1\\0", "DS");
        put(0x0028, 0x0030, "0.5\\0.5", "DS");
        writer.GetFile().GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
        writer.GetFile().GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
        char name[64];
        std::snprintf(name, sizeof(name), "/slice%04d.dcm", (k * 7919) % slices);  // names out of order
        writer.SetFileName((folder + name).c_str());
        if (!writer.Write()) std::fprintf(stderr, "cannot write %s\n", name);
        // ImageWriter keeps only x and y of a 2D image's origin: set the position again.
        gdcm::Reader reader;
        reader.SetFileName((folder + name).c_str());
        if (!reader.Read()) continue;
        gdcm::DataElement e(gdcm::Tag(0x0020, 0x0032));
        e.SetVR(gdcm::VR::DS);
        std::string value = position;
        if (value.size() % 2) value += ' ';
        e.SetByteValue(value.c_str(), static_cast<uint32_t>(value.size()));
        reader.GetFile().GetDataSet().Replace(e);
        gdcm::Writer rewrite;
        rewrite.SetFile(reader.GetFile());
        rewrite.SetFileName((folder + name).c_str());
        rewrite.Write();
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> paths;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--make-series") == 0 && i + 2 < argc) {
            makeSeries(argv[i + 1], std::atoi(argv[i + 2]));
            paths.push_back(argv[i + 1]);
            i += 2;
        } else {
            paths.push_back(argv[i]);
        }
    }
    for (const std::string& path : paths) {
        std::vector<double> seconds;
        dovetail::VolumeReadResult result;
        for (int run = 0; run < 3; ++run) {
            auto start = std::chrono::steady_clock::now();
            result = dovetail::readVolumeFile(path);
            seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
        std::sort(seconds.begin(), seconds.end());
        const glm::ivec3 d = result.volume.dims;
        std::printf("%s: %dx%dx%d %s, median %.3f s (min %.3f, max %.3f) over 3 reads\n", path.c_str(), d.x, d.y, d.z,
                    dovetail::scalarTypeName(result.volume.voxels.type()), seconds[1], seconds[0], seconds[2]);
    }
    return 0;
}
