#include "render/intra_slab_order.h"

#include <stdexcept>
#include <string>

namespace dovetail {
namespace {
SlabOrderingFactory providedAssignments = nullptr;
}

void provideSlabAssignments(SlabOrderingFactory factory) { providedAssignments = factory; }

std::unique_ptr<SlabOrdering> makeSlabAssignment(SlabAssignment assignment) {
    std::unique_ptr<SlabOrdering> ordering = providedAssignments ? providedAssignments(assignment) : nullptr;
    if (!ordering)
        throw std::runtime_error(std::string("slab assignment '") + slabAssignmentName(assignment) +
                                 "' is the benchmark's (the paper's alternatives): this program does not provide it");
    return ordering;
}

}  // namespace dovetail
