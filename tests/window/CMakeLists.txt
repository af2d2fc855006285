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
