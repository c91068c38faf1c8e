# Golden images: small scenes in scenes/, references in ref/, compared with OpenImageIO.
# `YUZ_UPDATE_GOLDEN=1 ctest -R golden` rewrites the references (see README.md).
yuz_add_test(golden
  SOURCES golden_test.cpp golden_render.cpp image_compare.cpp
  DEPS yuz::schedule OpenImageIO::OpenImageIO fmt::fmt)
