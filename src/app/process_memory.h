// How the vkx3d process uses memory: a setting of the command line's, never of the library
// (libvkx3d leaves malloc as its host program set it).
#pragma once

// Makes freed memory stay in the process for the next allocation instead of going back to
// the system (glibc: no mmap'd chunks, no trimming). Fresh memory costs the kernel's
// clearing of each page on first touch; the text, fields and polygons of a 1M-triangle
// model, freed as the next step starts, would otherwise be handed back and then cleared
// again for the mesh, the upload and lavapipe's vertex buffers. Halves that model's flatten
// time; the peak RSS barely moves, since these arrays are freed before the biggest come.
// Called once, first thing in main.
void keepFreedMemory();
