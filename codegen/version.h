#pragma once

namespace hisnet::codegen {

/// Version of the code generator. It is part of every spec hash, so bumping it marks every
/// generated file stale. Bump it whenever the emitted text changes for the same input.
inline constexpr const char* kGeneratorVersion = "hisnet-codegen 0.2.0";

/// Version of the C ABI of emitted evaluators (entry-point signature, metadata entry points).
/// runtime/jit checks it at load time (runtime::jit::kGeneratedAbiVersion must be equal).
inline constexpr int kAbiVersion = 1;

}  // namespace hisnet::codegen
