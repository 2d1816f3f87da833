#include "tests/io/synthetic_dicom.h"

#include <cstdio>
#include <vector>

#include <gdcmDataElement.h>
#include <gdcmTag.h>
#include <gdcmTransferSyntax.h>
#include <gdcmVR.h>
#include <gdcmWriter.h>
#include <gtest/gtest.h>

namespace dovetail::synthetic {
namespace {

void putBytes(gdcm::DataSet& data, uint16_t group, uint16_t element, gdcm::VR vr, std::string bytes) {
    gdcm::DataElement value(gdcm::Tag(group, element));
    value.SetVR(vr);
    if (bytes.size() % 2) bytes += vr == gdcm::VR::UI ? '\0' : ' ';  // DICOM values have even lengths
    value.SetByteValue(bytes.data(), static_cast<uint32_t>(bytes.size()));
    data.Insert(value);
}

void putUnsignedShort(gdcm::DataSet& data, uint16_t group, uint16_t element, int number) {
    char bytes[2] = {static_cast<char>(number & 0xff), static_cast<char>((number >> 8) & 0xff)};
    putBytes(data, group, element, gdcm::VR::US, std::string(bytes, 2));
}

std::string decimals(std::initializer_list<double> values, int digits) {
    std::string text;
    for (double v : values) {
        char item[64];
        std::snprintf(item, sizeof(item), "%.*f", digits, v);
        text += (text.empty() ? "" : "\\") + std::string(item);
    }
    return text;
}

}  // namespace

void writeSyntheticDicom(const std::string& path, const SyntheticSlice& slice) {
    gdcm::Writer writer;
    writer.SetFileName(path.c_str());
    gdcm::File& file = writer.GetFile();
    file.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    gdcm::DataSet& data = file.GetDataSet();
    putBytes(data, 0x0008, 0x0008, gdcm::VR::CS, slice.imageType);
    putBytes(data, 0x0008, 0x0016, gdcm::VR::UI, "1.2.840.10008.5.1.4.1.1.2");  // CT Image Storage
    putBytes(data, 0x0008, 0x0018, gdcm::VR::UI, slice.instanceUid);
    putBytes(data, 0x0008, 0x0060, gdcm::VR::CS, "CT");
    putBytes(data, 0x0008, 0x103e, gdcm::VR::LO, "synthetic");
    putBytes(data, 0x0020, 0x000d, gdcm::VR::UI, "1.2.826.0.1.3680043.10.543");
    putBytes(data, 0x0020, 0x000e, gdcm::VR::UI, slice.seriesUid);
    putBytes(data, 0x0020, 0x0013, gdcm::VR::IS, std::to_string(slice.instance));
    putBytes(data, 0x0020, 0x0032, gdcm::VR::DS,
             decimals({slice.position.x, slice.position.y, slice.position.z}, slice.positionDecimals));
    putBytes(data, 0x0020, 0x0037, gdcm::VR::DS,
             decimals({slice.row.x, slice.row.y, slice.row.z, slice.column.x, slice.column.y, slice.column.z}, 8));
    if (slice.imagesInMosaic > 0) {
        putBytes(data, 0x0019, 0x0010, gdcm::VR::LO, "SIEMENS MR HEADER");
        putUnsignedShort(data, 0x0019, 0x100a, slice.imagesInMosaic);
    }
    putUnsignedShort(data, 0x0028, 0x0002, 1);  // samples per pixel
    putBytes(data, 0x0028, 0x0004, gdcm::VR::CS, "MONOCHROME2");
    putUnsignedShort(data, 0x0028, 0x0010, slice.rows);
    putUnsignedShort(data, 0x0028, 0x0011, slice.columns);
    putBytes(data, 0x0028, 0x0030, gdcm::VR::DS, decimals({slice.pixelSpacing[0], slice.pixelSpacing[1]}, 6));
    putUnsignedShort(data, 0x0028, 0x0100, 16);
    putUnsignedShort(data, 0x0028, 0x0101, 16);
    putUnsignedShort(data, 0x0028, 0x0102, 15);
    putUnsignedShort(data, 0x0028, 0x0103, 1);  // signed
    std::vector<short> pixels(static_cast<size_t>(slice.rows) * slice.columns, slice.value);
    gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
    pixelData.SetVR(gdcm::VR::OW);
    pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()), static_cast<uint32_t>(pixels.size() * 2));
    data.Insert(pixelData);
    if (!writer.Write()) ADD_FAILURE() << "GDCM could not write " << path;
}

}  // namespace dovetail::synthetic
