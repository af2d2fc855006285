// output_file.h - every file the runtime writes (pictures, the program cache) is complete or
// absent, and every failure to write anything (those files, --record, --frame-log, the
// stats line) is named. The guarantees are listed in docs/failures.md.
#pragma once
#include <cstdio>
#include <functional>
#include <string>

namespace p3d {

// What a writer does with the open file: writes to `f`, returns false on failure (setting
// `why` when it knows more than errno, e.g. "PNG encoding failed: ...").
using WriteBody = std::function<bool(std::FILE* f, std::string& why)>;

// Writes `path` all or nothing. The bytes go to a temporary file in the same directory that
// has no name (O_TMPFILE; a file system without it gets a hidden name, see below), which
// becomes `path` in one step (link or rename): a reader sees the old file or the new one,
// never half of one; on any failure the old file is untouched and nothing is left behind.
//  - A symbolic link is followed: its target is written (as open() would), the link stays.
//  - An existing file marked read-only (no write bit) is refused, not replaced; otherwise
//    the new file keeps the old one's permission bits.
//  - A FIFO or a device (/dev/null, /dev/full), or any path under /dev or /proc (/dev/stdout,
//    also when it is a file the shell opened), is written in place: renaming onto it would
//    replace the node itself.
//  - Named temporaries (".NAME.p3d-tmp-PID-N") are removed on SIGINT, SIGTERM and SIGHUP
//    (removeTemporaryFiles()), and the first write into a directory removes those of
//    processes that no longer exist (a SIGKILL).
// On failure returns false with error = "cannot write PATH: WHY" (WHY from errno or body).
// unnamed = false always takes a named temporary (what a file system without O_TMPFILE
// gets; the tests use it to check the signal and sweep paths).
bool writeFileWhole(const std::string& path, const WriteBody& body, std::string& error, bool unnamed = true);

// Opens a file the runtime writes piece by piece and others may read as it grows (--record,
// --frame-log): truncated and written in place (a killed run leaves what it had written),
// a symbolic link followed; a directory or a file marked read-only is refused. nullptr
// with `why` on failure.
std::FILE* openOutputStream(const std::string& path, std::string& why);

// One checked write to a stream the runtime writes piece by piece (--record, --frame-log,
// standard output): the text is written and flushed; false with `why` (errno's text) if any
// of it could not be.
bool writeChecked(std::FILE* f, const std::string& text, std::string& why);

// Removes this process's named temporary files now. Async-signal-safe: the SIGINT/SIGTERM/
// SIGHUP handlers (runtime/main/process_setup.cpp) call it before re-raising the signal.
void removeTemporaryFiles();

// Removes the named temporaries that processes no longer running left in `dir` (what
// writeFileWhole does once per directory); returns how many. For the tests.
int sweepDeadTemporaries(const std::string& dir);

}  // namespace p3d
