# Real-window tests: test_window.sh drives sketches in an Xvfb window with xdotool.
#
#   window_input  tests/sketches/input_probe: mouse positions, pmouse, buttons, drag, keys,
#                 auto-repeat, ESC, checked against the probe's log
#   window_image  sketches/shininess: the real mouse moves the highlight; the window's frames
#                 match headless runs with the same --mouse
#
# Both need xvfb-run and xdotool (scripts/deps.sh test). Without them the tests skip
# (exit 77), or fail when the environment variable CI is set (checked when the test runs).
# input_probe and shininess are ordinary executables, built by `cmake --build`.
find_program(P3D_XVFB_RUN xvfb-run)
find_program(P3D_XDOTOOL xdotool)
set(P3D_WINDOW_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/test_window.sh)

foreach(mode input image)
  if(P3D_XVFB_RUN AND P3D_XDOTOOL)
    add_test(NAME window_${mode}
             COMMAND ${P3D_XVFB_RUN} -a -s "-screen 0 1024x768x24"
                     env P3D_XVFB=1 bash ${P3D_WINDOW_SCRIPT} ${mode} $<TARGET_FILE_DIR:input_probe>)
  else()
    # Not found at configure time: the script finds them missing too and skips (or fails
    # under CI). It never uses the desktop's display.
    add_test(NAME window_${mode}
             COMMAND bash ${P3D_WINDOW_SCRIPT} ${mode} $<TARGET_FILE_DIR:input_probe>)
  endif()
  # One window test at a time: each keeps a sketch busy at 60 fps and their waits have
  # deadlines, so two at once on a small machine only make both slower.
  set_tests_properties(window_${mode} PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 240 LABELS window RESOURCE_LOCK p3d_window)
endforeach()

# test_live.sh: the chapter sketches live (mouse, keys, close button, --record replay,
# resizing, the frame rate in the title); see the script's header. `close` needs wm_delete,
# a tiny Xlib program that sends WM_DELETE_WINDOW as a window manager's close button does
# (Xvfb has no window manager); built only when Xlib's headers are there (libx11-dev).
find_package(X11)
if(X11_FOUND)
  add_executable(wm_delete wm_delete.c)
  target_include_directories(wm_delete PRIVATE ${X11_INCLUDE_DIR})
  target_link_libraries(wm_delete PRIVATE ${X11_LIBRARIES})
  # x_pointer: tests/bench/latency.sh moves the pointer with it over one X connection.
  add_executable(x_pointer x_pointer.c)
  target_include_directories(x_pointer PRIVATE ${X11_INCLUDE_DIR})
  target_link_libraries(x_pointer PRIVATE ${X11_LIBRARIES})
endif()
set(P3D_LIVE_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/test_live.sh)
foreach(mode mouse keys close replay resize title)
  if(P3D_XVFB_RUN AND P3D_XDOTOOL)
    add_test(NAME window_live_${mode}
             COMMAND ${P3D_XVFB_RUN} -a -s "-screen 0 1024x768x24"
                     env P3D_XVFB=1 bash ${P3D_LIVE_SCRIPT} ${mode} $<TARGET_FILE_DIR:input_probe>)
  else()
    add_test(NAME window_live_${mode} COMMAND bash ${P3D_LIVE_SCRIPT} ${mode} $<TARGET_FILE_DIR:input_probe>)
  endif()
  set_tests_properties(window_live_${mode} PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS window RESOURCE_LOCK p3d_window)
endforeach()
