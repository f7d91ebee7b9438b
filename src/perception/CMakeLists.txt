# OpenCV's core, imgproc and imgcodecs (Debian's libopencv-{core,imgproc,imgcodecs}-dev, a fraction
# of libopencv-dev; they carry no CMake package, so headers and libraries are found directly).
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE opencv_core REQUIRED)
find_library(OPENCV_IMGPROC opencv_imgproc REQUIRED)
find_library(OPENCV_IMGCODECS opencv_imgcodecs REQUIRED)

cogil_module(perception SOURCES camera.cpp render.cpp objects.cpp skeleton.cpp bvh.cpp acquisition.cpp
             recording.cpp DEPS cogil::core)
target_include_directories(cogil_perception SYSTEM PUBLIC ${OPENCV_INCLUDE_DIR})
target_link_libraries(cogil_perception PUBLIC ${OPENCV_IMGCODECS} ${OPENCV_IMGPROC} ${OPENCV_CORE})

cogil_test(perception_test SOURCES test/perception_test.cpp test/grip_test.cpp DEPS cogil::perception)
cogil_test(perception_reader_regressions_test SOURCES test/reader_regressions_test.cpp DEPS cogil::perception)
