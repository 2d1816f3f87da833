#include "scene/voxel_data.h"

namespace dovetail {
namespace {
struct TypeInfo {
    ScalarType type;
    const char* name;
    size_t size;
};
constexpr TypeInfo kTypes[] = {{ScalarType::UInt8, "uint8", 1},   {ScalarType::Int8, "int8", 1},
                               {ScalarType::UInt16, "uint16", 2}, {ScalarType::Int16, "int16", 2},
                               {ScalarType::UInt32, "uint32", 4}, {ScalarType::Int32, "int32", 4},
                               {ScalarType::Float32, "float32", 4}, {ScalarType::Float64, "float64", 8}};
}  // namespace

size_t scalarSize(ScalarType type) {
    for (const TypeInfo& t : kTypes)
        if (t.type == type) return t.size;
    return 1;
}

const char* scalarTypeName(ScalarType type) {
    for (const TypeInfo& t : kTypes)
        if (t.type == type) return t.name;
    return "unknown";
}

bool parseScalarType(const std::string& name, ScalarType& type) {
    for (const TypeInfo& t : kTypes)
        if (name == t.name) {
            type = t.type;
            return true;
        }
    return false;
}

}  // namespace dovetail
