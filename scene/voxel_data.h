#pragma once
// Voxels in their native scalar type (a CT's int16 stays int16: a volume costs
// its voxels once in RAM), x fastest, then y, then z.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace dovetail {

enum class ScalarType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32, Float64 };

size_t scalarSize(ScalarType type);
const char* scalarTypeName(ScalarType type);
// "uint8", "int16", "float32", ...; false for an unknown name.
bool parseScalarType(const std::string& name, ScalarType& type);

class VoxelData {
public:
    void allocate(ScalarType type, size_t count) {
        type_ = type;
        count_ = count;
        bytes_.assign(count * scalarSize(type), 0);
    }
    ScalarType type() const { return type_; }
    size_t count() const { return count_; }
    bool empty() const { return count_ == 0; }
    uint8_t* bytes() { return bytes_.data(); }
    const uint8_t* bytes() const { return bytes_.data(); }
    size_t byteCount() const { return bytes_.size(); }

    double at(size_t i) const {
        switch (type_) {
            case ScalarType::UInt8: return bytes_[i];
            case ScalarType::Int8: return static_cast<int8_t>(bytes_[i]);
            case ScalarType::UInt16: return load<uint16_t>(i);
            case ScalarType::Int16: return load<int16_t>(i);
            case ScalarType::UInt32: return load<uint32_t>(i);
            case ScalarType::Int32: return load<int32_t>(i);
            case ScalarType::Float32: return load<float>(i);
            case ScalarType::Float64: return load<double>(i);
        }
        return 0.0;
    }
    template <typename T>
    void set(size_t i, T value) {
        std::memcpy(&bytes_[i * sizeof(T)], &value, sizeof(T));
    }
    // Same type and the same bytes.
    bool operator==(const VoxelData&) const = default;

private:
    template <typename T>
    double load(size_t i) const {
        T value;
        std::memcpy(&value, &bytes_[i * sizeof(T)], sizeof(T));
        return static_cast<double>(value);
    }
    ScalarType type_ = ScalarType::Float32;
    size_t count_ = 0;
    std::vector<uint8_t> bytes_;
};

}  // namespace dovetail
