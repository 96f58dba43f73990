// Big arrays (the text, fields and meshes of a model of millions of triangles) asked to be
// backed by 2 MiB pages. Touching fresh memory 4 KiB at a time costs a page fault each, which
// was a quarter of parsing and flattening a 1M-triangle mesh; Linux's transparent huge pages
// in "madvise" mode (Debian's default) fault such arrays in 512 times less often.
#pragma once
#include <cstddef>
#include <vector>

// Asks for huge pages on the whole 2 MiB pages inside [data, data + bytes), before they are
// first touched. Small ranges, and systems without transparent huge pages, are left alone.
void adviseHugePages(const void* data, size_t bytes);

// reserve(n), with the new storage advised (when it is big) before anything writes it.
template <class T, class A>
void reserveHuge(std::vector<T, A>& v, size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(n);
  adviseHugePages(v.data() + v.size(), (v.capacity() - v.size()) * sizeof(T));
}
