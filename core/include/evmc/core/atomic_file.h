// The one way evmc writes a file (projects, scripts, CSV, JSON, images, PDFs, tables, logs): the
// bytes go to a temporary file in the target's folder, every write, the flush to disk and the rename
// are checked, and on any failure the temporary file is removed and the old file stays
// byte-identical. The message says why (no space, read-only file system, permission, ...).
#pragma once

#include "evmc/core/message.h"

#include <optional>
#include <string>
#include <string_view>

namespace evmc::core {

// Replaces the contents of `path` by `bytes` (creating the file if needed). nullopt on success,
// otherwise the reason, with `path` as the location.
std::optional<Diagnostic> writeFileAtomically(const std::string& path, std::string_view bytes);

// The write(2) the writer uses; tests replace it by a failing device where no small file system can
// be mounted. nullptr restores the real one.
using WriteFunction = long (*)(int fd, const void* data, unsigned long size);
void setWriteFunctionForTesting(WriteFunction write);

} // namespace evmc::core
