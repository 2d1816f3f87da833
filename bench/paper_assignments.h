#pragma once
// The paper's rejected alternatives to bucketing (render.slab_assignment), for
// the benchmark: the same images as the buckets at other costs. Not on the
// production path: a program that offers them calls provide() once.
//   naive:       every translucent triangle in every slab (the clip planes cut them);
//   active-list: the slabs swept back to front, a triangle active from the
//                first slab its depth range reaches to the last;
//   cpu-clip:    every triangle cut to every slab it meets on the CPU (Fig. 9).
#include "render/intra_slab_order.h"

namespace dovetail::paper_assignments {

// Makes render.slab_assignment naive, active-list and cpu-clip available to
// every SlabRenderer of the program.
void provide();

}  // namespace dovetail::paper_assignments
