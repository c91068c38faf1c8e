# End-to-end tests of `yuz render`: frame splits, threads, kill and resume, Ctrl-C, bad scenes.
yuz_add_test(render_cli
  SOURCES render_cli_test.cpp
  DEPS OpenImageIO::OpenImageIO)
