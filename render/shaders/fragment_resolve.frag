#version 450 core
// Sorts one slab's fragments of this pixel by depth and composites them, far
// to near; the result is blended over the frame, and the list is emptied.
// MAX_LAYERS comes from fragment_lists.cpp: 32, more after a frame overflowed
// it. A pixel with more fragments in one slab composites the first MAX_LAYERS
// of its list and counts itself (overflowedPixels): the renderer then doubles
// MAX_LAYERS and draws the frame again.
// At equal depth the later drawn (the later mesh in scene order, then the
// later triangle) is in front, as storage order paints them.
struct ListNode {
    vec4 color;
    float depth;
    uint next;
    uint drawIndex;
    uint unused;
};
layout(std430, binding = 3) buffer FragmentNodes {
    uint nodeCount;
    uint droppedNodes;
    uint capacity;
    uint overflowedPixels;
    uint unused0, unused1, unused2, unused3;
    ListNode nodes[];
};
layout(r32ui, binding = 0) uniform coherent uimage2D listHeads;
out vec4 fragmentColor;

// Composited before: farther, or as far and drawn earlier.
bool before(float depthA, uint drawA, float depthB, uint drawB) {
    return depthA > depthB || (depthA == depthB && drawA < drawB);
}

void main() {
    uint index = imageAtomicExchange(listHeads, ivec2(gl_FragCoord.xy), 0xFFFFFFFFu);
    if (index == 0xFFFFFFFFu) discard;
    vec4 colors[MAX_LAYERS];
    float depths[MAX_LAYERS];
    uint draws[MAX_LAYERS];
    int n = 0;
    while (index != 0xFFFFFFFFu && n < MAX_LAYERS) {
        colors[n] = nodes[index].color;
        depths[n] = nodes[index].depth;
        draws[n] = nodes[index].drawIndex;
        index = nodes[index].next;
        ++n;
    }
    // More in the list: counted, and the renderer grows MAX_LAYERS. (Walking
    // on to count them made llvmpipe lose a layer of other pixels in the
    // same 4x4 block, measured: tests/render/per_pixel_test.cpp.)
    if (index != 0xFFFFFFFFu) atomicAdd(overflowedPixels, 1u);
    // Insertion sort, farthest first.
    for (int i = 1; i < n; ++i) {
        vec4 c = colors[i];
        float d = depths[i];
        uint k = draws[i];
        int j = i;
        for (; j > 0; --j) {
            if (!before(d, k, depths[j - 1], draws[j - 1])) break;
            colors[j] = colors[j - 1];
            depths[j] = depths[j - 1];
            draws[j] = draws[j - 1];
        }
        colors[j] = c;
        depths[j] = d;
        draws[j] = k;
    }
    vec4 result = vec4(0.0);
    for (int i = 0; i < n; ++i) result = colors[i] + (1.0 - colors[i].a) * result;
    fragmentColor = result;
}
