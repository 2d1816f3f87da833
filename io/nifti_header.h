#pragma once
// The NIfTI header fields niftilib refuses without saying which (it returns no
// image and prints its own line): checked first, so the error names the field.
#include <string>

namespace dovetail {

// Throws an InputError naming the file and the field (sizeof_hdr, magic,
// dim[k], datatype, or header when it is cut short). Plain or gzipped files.
void checkNiftiHeader(const std::string& path);

}  // namespace dovetail
