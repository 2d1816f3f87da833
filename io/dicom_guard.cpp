// GDCM ends the process on an assertion for some malformed files (a DICOMDIR
// with a broken meta header does it). So DICOM is read in a child process:
// a crash there becomes a clear error here, and nothing is lost.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/input_error.h"
#include "io/volume_file.h"

namespace dovetail {

void prepareDicomParser();
VolumeReadResult readDicomVolumeInProcess(const std::string& path, const VolumeReadOptions& options,
                                          const std::vector<std::string>& excluded, char* progress);
// The most address space the child may use: a 2^30-voxel float volume twice over.
constexpr rlim_t kChildAddressSpace = rlim_t(10) << 30;
// Room for the path of the file being parsed, shared with the child.
extern const size_t kProgressBytes = 4096;

namespace {

bool writeAll(int fd, const void* data, size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        ssize_t n = ::write(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= static_cast<size_t>(n);
    }
    return true;
}

bool readAll(int fd, void* data, size_t size) {
    char* p = static_cast<char*>(data);
    while (size > 0) {
        ssize_t n = ::read(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= static_cast<size_t>(n);
    }
    return true;
}

// The message: an 8-byte length, a JSON header, then the voxel bytes.
void sendResult(int fd, const VolumeReadResult& result) {
    const Volume& v = result.volume;
    nlohmann::json j;
    j["format"] = result.format;
    j["dims"] = {v.dims.x, v.dims.y, v.dims.z};
    j["type"] = scalarTypeName(v.voxels.type());
    std::vector<double> affine;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) affine.push_back(v.indexToLocal[c][r]);
    j["affine"] = affine;
    j["modality"] = v.modality;
    j["name"] = v.name;
    j["window"] = {v.windowCenter, v.windowWidth};
    j["warnings"] = result.warnings;
    nlohmann::json series = nlohmann::json::array();
    for (const DicomSeriesSummary& s : result.series) {
        nlohmann::json orientations = nlohmann::json::array();
        for (const DicomOrientationSummary& o : s.orientations)
            orientations.push_back({o.label, {o.row.x, o.row.y, o.row.z}, {o.column.x, o.column.y, o.column.z}, o.files});
        series.push_back({s.uid, s.description, s.modality, s.files, orientations});
    }
    j["series"] = series;
    j["slice_grid_deviation"] = result.sliceGridDeviation;
    j["bytes"] = v.voxels.byteCount();
    std::string header = j.dump();
    uint64_t size = header.size();
    writeAll(fd, &size, sizeof(size)) && writeAll(fd, header.data(), header.size()) &&
        writeAll(fd, v.voxels.bytes(), v.voxels.byteCount());
}

void sendError(int fd, const InputError& error) {
    nlohmann::json j = {{"error", true}, {"file", error.file()}, {"field", error.field()}, {"message", error.what()}};
    std::string header = j.dump();
    uint64_t size = header.size();
    writeAll(fd, &size, sizeof(size)) && writeAll(fd, header.data(), header.size());
}

// One attempt in a child. Returns false when the child died; `lastFile` is
// then the file it was parsing.
bool readInChild(const std::string& path, const VolumeReadOptions& options, const std::vector<std::string>& excluded,
                 VolumeReadResult& result, std::string& lastFile) {
    int pipeEnds[2];
    if (::pipe(pipeEnds) != 0) throw InputError(path, "", "cannot start the DICOM reader");
    void* shared = ::mmap(nullptr, kProgressBytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (shared == MAP_FAILED) throw InputError(path, "", "cannot start the DICOM reader");
    char* progress = static_cast<char*>(shared);
    progress[0] = '\0';
    pid_t child = ::fork();
    if (child < 0) throw InputError(path, "", "cannot start the DICOM reader");
    if (child == 0) {
        ::close(pipeEnds[0]);
        // GDCM's assertion messages would only confuse: the parent reports.
        struct rlimit noCore = {0, 0};  // a crash here writes no core file
        ::setrlimit(RLIMIT_CORE, &noCore);
#if !defined(__SANITIZE_ADDRESS__)
        // A corrupt length can make GDCM allocate gigabytes: cap the child
        // (AddressSanitizer reserves its own address space, so not there).
        struct rlimit memory = {kChildAddressSpace, kChildAddressSpace};
        ::setrlimit(RLIMIT_AS, &memory);
#endif
        int devNull = ::open("/dev/null", O_WRONLY);
        if (devNull >= 0) ::dup2(devNull, STDERR_FILENO);
        try {
            sendResult(pipeEnds[1], readDicomVolumeInProcess(path, options, excluded, progress));
        } catch (const InputError& error) {
            sendError(pipeEnds[1], error);
        } catch (const std::exception& error) {
            sendError(pipeEnds[1], InputError(path, "", error.what()));
        }
        ::_exit(0);
    }
    ::close(pipeEnds[1]);
    uint64_t size = 0;
    std::string header;
    bool received = readAll(pipeEnds[0], &size, sizeof(size)) && size < (1u << 30);
    if (received) {
        header.resize(size);
        received = readAll(pipeEnds[0], header.data(), size);
    }
    nlohmann::json j;
    if (received) {
        j = nlohmann::json::parse(header, nullptr, false);
        received = j.is_object();
    }
    bool isError = received && j.contains("error");
    if (received && !isError) {
        Volume& v = result.volume;
        result.format = j["format"];
        v.dims = glm::ivec3(j["dims"][0].get<int>(), j["dims"][1].get<int>(), j["dims"][2].get<int>());
        ScalarType type = ScalarType::Int16;
        parseScalarType(j["type"].get<std::string>(), type);
        size_t count = static_cast<size_t>(v.dims.x) * v.dims.y * v.dims.z;
        v.voxels.allocate(type, count);
        received = j["bytes"].get<size_t>() == v.voxels.byteCount() &&
                   readAll(pipeEnds[0], v.voxels.bytes(), v.voxels.byteCount());
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) v.indexToLocal[c][r] = j["affine"][c * 4 + r].get<double>();
        v.modality = j["modality"];
        v.name = j["name"];
        v.windowCenter = j["window"][0];
        v.windowWidth = j["window"][1];
        result.warnings = j["warnings"].get<std::vector<std::string>>();
        for (const auto& s : j["series"]) {
            DicomSeriesSummary summary{s[0], s[1], s[2], s[3].get<size_t>(), {}};
            for (const auto& o : s[4])
                summary.orientations.push_back({o[0], {o[1][0], o[1][1], o[1][2]}, {o[2][0], o[2][1], o[2][2]},
                                                o[3].get<size_t>()});
            result.series.push_back(summary);
        }
        result.sliceGridDeviation = j["slice_grid_deviation"].get<double>();
    }
    ::close(pipeEnds[0]);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    lastFile = std::string(progress, strnlen(progress, kProgressBytes));  // the file the child was on
    ::munmap(shared, kProgressBytes);
    if (isError) {
        std::string file = j["file"].get<std::string>(), field = j["field"].get<std::string>();
        std::string text = j["message"].get<std::string>();
        std::string lead = file + (field.empty() ? "" : ": " + field) + ": ";
        if (text.rfind(lead, 0) == 0) text = text.substr(lead.size());
        throw InputError(file, field, text);
    }
    return received && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

VolumeReadResult readDicomVolume(const std::string& path, const VolumeReadOptions& options) {
    prepareDicomParser();
    std::vector<std::string> excluded;
    for (int attempt = 0; attempt < 64; ++attempt) {
        VolumeReadResult result;
        std::string lastFile;
        if (readInChild(path, options, excluded, result, lastFile)) {
            for (const std::string& file : excluded)
                result.warnings.push_back(file + ": corrupt (the DICOM parser failed on it) and was left out");
            return result;
        }
        if (lastFile.empty() || std::find(excluded.begin(), excluded.end(), lastFile) != excluded.end())
            break;
        excluded.push_back(lastFile);
        if (lastFile == path) break;  // a single file: nothing is left to read
    }
    throw InputError(excluded.empty() ? path : excluded.back(), "",
                     "corrupt: the DICOM parser (GDCM) failed on this input");
}

}  // namespace dovetail
