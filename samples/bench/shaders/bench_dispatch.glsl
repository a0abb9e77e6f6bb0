// facet-bench's empty dispatch: no work and no resources, so that a dispatch costs only what the API and the
// RHI above it spend on it.
#shader comp
layout(local_size_x = 1) in;

void main() {}
