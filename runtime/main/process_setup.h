// process_setup.h - what main() makes sure of before anything else runs.
#pragma once

namespace p3d {

// 1. Descriptors 0, 1 and 2 are open. One closed by the caller (`>&-`) gets /dev/null opened
//    the wrong way round (stdout read-only, stdin write-only): the slot is taken, so the next
//    file the runtime opens (a --record file) can never become standard output, and writes
//    to it still fail as they would on the closed descriptor (the stats line then reports it).
// 2. SIGINT, SIGTERM and SIGHUP remove the runtime's temporary files and then end the process
//    by the same signal (exit status 128 + n), as the default action would; one the caller
//    set to be ignored (nohup) stays ignored.
// 3. SIGPIPE is ignored, as the JVM does: a write to a closed pipe fails with EPIPE and is
//    reported like any failed write (the sketch's own println is dropped, as Java's is).
void setUpProcess();

}  // namespace p3d
