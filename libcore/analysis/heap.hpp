#pragma once
// The AD passes over the templated kinematics build vectors of a few hundred kB per
// evaluation (one entry per material point, grown by push_back). With glibc's default
// trimming these pages go back to the kernel after every pass and fault in again: measured
// on Test Config 1 (324 plate points), a hyper-dual pass of the Lagrangian took 1.5 ms
// instead of 0.16 ms, and equationsOfMotion 33 ms instead of 6 ms. Tools that evaluate
// derivatives many times call this once at start-up. (The lasting fix is a reserve() in
// dynamics::sampleSystem; see the issue 5 note.)
namespace dsdsa::analysis {

/// Keeps freed heap pages in the process (glibc: mmap threshold 64 MB, trim threshold
/// 256 MB). No effect elsewhere. Process-wide; call from main, not from library code.
void retainHeapPages();

}  // namespace dsdsa::analysis
