// The one entry point every fuzz target defines (libFuzzer's), shared by the libFuzzer build
// and the replay runner of the normal build (fuzz_replay_main.cc).
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
