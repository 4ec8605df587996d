// Fuzz targets: the input readers and mesh validation. Each target writes the bytes
// to a scratch file (the readers take paths), reads it, and, where the read succeeds, runs the
// validation that follows in ipvf on a fixed 32-face mesh. A target may reject its input; it
// must never crash, hang or trip a sanitizer, and where it checks a contract (the mesh target: a
// read mesh is valid, and written and read again it is the same mesh) a violation aborts. Built
// twice: into libFuzzer binaries (tests/fuzz/fuzz_main.cc, -DIPVF_FUZZ=ON with clang) and into the
// test suite, which replays the committed corpus (tests/fuzz/corpus/<target>/) through the same
// functions.
#ifndef IPVF_TESTS_FUZZ_FUZZ_TARGETS_H_
#define IPVF_TESTS_FUZZ_FUZZ_TARGETS_H_

#include <cstddef>
#include <cstdint>
#include <string>

namespace ipvf::fuzz {

int FuzzConstraints(const uint8_t* data, size_t size);  // text constraints + PrepareConstraints
int FuzzRawField(const uint8_t* data, size_t size);     // .rawfield + RawFieldToFrameField
int FuzzFfield(const uint8_t* data, size_t size);       // .ffield + RawFieldToFrameField
int FuzzDmat(const uint8_t* data, size_t size);         // ascii/binary DMAT + constraint table
int FuzzMesh(const uint8_t* data, size_t size);         // OBJ, OFF or PLY (first byte) + validation
int FuzzResult(const uint8_t* data, size_t size);  // ipvf_render's readers (first byte: which file)
int FuzzStrokes(const uint8_t* data, size_t size);  // strokes file + tracing + PrepareConstraints

// The target of a name above ("constraints", "rawfield", "ffield", "dmat", "mesh", "result",
// "strokes"), or null.
using Target = int (*)(const uint8_t*, size_t);
Target TargetByName(const std::string& name);

}  // namespace ipvf::fuzz

#endif  // IPVF_TESTS_FUZZ_FUZZ_TARGETS_H_
