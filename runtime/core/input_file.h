// input_file.h - every file the runtime reads (the events file, fonts, the program cache,
// pictures read back by tests) is checked to be what it must be before it is read: a
// readable regular file, or a pipe where the input streams (--events), or the null device.
// Anything else (a directory, a device, a FIFO where a file is expected, /proc/self/mem)
// is refused with a reason instead of being read as empty, blocking, or never ending.
#pragma once
#include <cstddef>
#include <string>

namespace p3d {

// True when `path` is a readable regular file; otherwise false and `why` says what it is
// ("No such file or directory", "it is a directory", "it is a FIFO, not a regular file",
// "File name too long", "Too many levels of symbolic links", ...). For libraries that open
// the path themselves (FreeType, libpng).
bool isReadableRegularFile(const std::string& path, std::string& why);

// Opens `path` for reading when it is a regular file, the null device, or (allowPipe) a
// FIFO or pipe; returns the descriptor, or -1 with `why`. Never opens anything else, so it
// never blocks on a FIFO that is not allowed.
int openInputFile(const std::string& path, bool allowPipe, std::string& why);

// The whole contents of such a file, at most maxBytes (more is refused: "larger than N MB").
// A read error (EIO from /proc/self/mem) is a failure, never a short text.
bool readInputFile(const std::string& path, bool allowPipe, size_t maxBytes, std::string& text,
                   std::string& why);

}  // namespace p3d
