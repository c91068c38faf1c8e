# image: OpenColorIO colour pipeline, EXR frames for compositing, PNG previews, the preview movie.

# Debian 12's OpenColorIOConfig.cmake lives in /usr/share/cmake and so computes its prefix as
# "/", listing "/include" (which does not exist) as an include folder; drop folders that are
# not there. The headers themselves are in /usr/include.
get_target_property(ocio_dirs OpenColorIO::OpenColorIO INTERFACE_INCLUDE_DIRECTORIES)
if(ocio_dirs)
  set(ocio_existing "")
  foreach(dir IN LISTS ocio_dirs)
    if(EXISTS "${dir}")
      list(APPEND ocio_existing "${dir}")
    endif()
  endforeach()
  set_target_properties(OpenColorIO::OpenColorIO PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${ocio_existing}")
endif()

yuz_add_module(image
  SOURCES
    color_pipeline.cpp ocio_names.cpp working_chromaticities.cpp
    cryptomatte.cpp frame_paths.cpp exr_parts.cpp exr_frame.cpp frame_check.cpp
    preview.cpp movie.cpp frame_output.cpp
  DEPS yuz::core OpenColorIO::OpenColorIO OpenImageIO::OpenImageIO OpenEXR::OpenEXR
    fmt::fmt nlohmann_json::nlohmann_json)
