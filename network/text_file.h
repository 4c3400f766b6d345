#pragma once
/// \file
/// Reading an input file with a size cap (issue 12): a netlist or a JSON file is read in blocks
/// and refused as soon as it exceeds the cap, so that `/dev/zero`, a FIFO or a huge file fails
/// at once with a message naming the file and the cap instead of being read whole into memory.

#include <cstddef>
#include <string>

namespace hisnet {

/// Largest input text file hisnet reads: 8 MiB. A netlist line is ~20 bytes, so this allows
/// ~400 000 elements, far beyond what the symbolic layer accepts (symbolic/nodal_analysis.h);
/// a --vehicle JSON file has ~40 numbers.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{8} << 20;

/// The whole content of `path`; UserError "cannot read <what> file '<path>'" when it cannot be
/// opened or read, and "<what> file '<path>' is larger than the N-byte cap" past `max_bytes`.
std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace hisnet
