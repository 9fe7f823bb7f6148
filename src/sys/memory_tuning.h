#pragma once

namespace fdp::sys {

// Loading a face scan allocates a few hundred MB in large blocks. On the virtual machines we run on, every
// fresh 4 KiB page costs a slow fault (measured: a 1M-vertex load spends a third of its time in them), while
// glibc can back the heap with transparent huge pages and keep large blocks in the heap for reuse, if told so
// before the process starts. This re-executes the program once with GLIBC_TUNABLES set for that; it returns
// (and the program goes on unchanged) when the tunables are already set, when FDP_NO_RELAUNCH is set, or
// when the re-exec fails. Call it first thing in main(), before any thread or window exists.
void relaunchWithMemoryTuning(char** argv);

}  // namespace fdp::sys
