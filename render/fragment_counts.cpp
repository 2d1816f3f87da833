#include "render/fragment_counts.h"

namespace dovetail {

FragmentQueries::FragmentQueries() { gl::GenQueries(kKinds, queries_); }

FragmentQueries::~FragmentQueries() { gl::DeleteQueries(kKinds, queries_); }

std::array<uint64_t, FragmentQueries::kKinds> FragmentQueries::results() const {
    std::array<uint64_t, kKinds> counts{};
    for (int k = 0; k < kKinds; ++k) gl::GetQueryObjectui64v(queries_[k], GL_QUERY_RESULT, &counts[k]);
    return counts;
}

}  // namespace dovetail
