# libvireloc: what a robot links. Depends on OpenCV, Eigen, Ceres and OMPL only;
# nothing here may include sim/ or renderers/.

# OMPL ships variables only; wrap them in a target so modules link it like the others.
add_library(vireloc_ompl INTERFACE)
target_include_directories(vireloc_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(vireloc_ompl INTERFACE ${OMPL_LIBRARIES})

set(VIRELOC_OPENCV opencv_core opencv_imgproc opencv_features2d opencv_calib3d opencv_imgcodecs opencv_dnn)

vireloc_module(NAME vireloc_core DIR src/common
  PUBLIC_DEPS Eigen3::Eigen opencv_core)
target_include_directories(vireloc_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:include>)
target_include_directories(vireloc_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

vireloc_module(NAME vireloc_points DIR src/points
  PUBLIC_DEPS vireloc_core opencv_features2d opencv_imgproc opencv_imgcodecs)

vireloc_module(NAME vireloc_objects DIR src/objects
  PUBLIC_DEPS vireloc_core opencv_calib3d opencv_dnn opencv_imgproc Ceres::ceres)

vireloc_module(NAME vireloc_planning DIR src/planning
  PUBLIC_DEPS vireloc_core vireloc_ompl opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)

vireloc_module(NAME vireloc_map DIR src/map
  PUBLIC_DEPS vireloc_points vireloc_objects)

# The default ORB vocabulary, trained once from real photographs shipped by Debian
# packages (mate-backgrounds, opencv-doc) -- never from our scenes' wallpapers.
# It is rebuilt only when it is missing or the recipe below changes: the command
# depends on a parameter file (rewritten only when its content changes), not on the
# training tool, so recompiling the library does not retrain.
set(VIRELOC_VOCAB_FORMAT_VERSION 1)  # must equal Vocabulary::kFormatVersion
set(VIRELOC_VOCAB_ARGS --k 10 --levels 5 --features 1500 --max-side 1280
  --max-descriptors 200000 --seed 20261214)
set(VIRELOC_VOCAB_FOLDERS /usr/share/backgrounds/mate /usr/share/doc/opencv-doc/examples/data)
set(VIRELOC_DEFAULT_VOCABULARY ${PROJECT_BINARY_DIR}/vocabulary/orb_k10_l5.vvoc)
file(GLOB_RECURSE vireloc_vocab_images LIST_DIRECTORIES false
  /usr/share/backgrounds/mate/*.jpg /usr/share/backgrounds/mate/*.png
  /usr/share/doc/opencv-doc/examples/data/*.jpg /usr/share/doc/opencv-doc/examples/data/*.png)
list(SORT vireloc_vocab_images)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/vocabulary/orb_k10_l5.recipe CONTENT
  "format ${VIRELOC_VOCAB_FORMAT_VERSION}\nargs ${VIRELOC_VOCAB_ARGS}\nimages ${vireloc_vocab_images}\n")
add_executable(vireloc_train_default_vocabulary tools/train_default_vocabulary.cpp)
target_link_libraries(vireloc_train_default_vocabulary PRIVATE vireloc_points)
vireloc_warnings(vireloc_train_default_vocabulary)
add_custom_command(OUTPUT ${VIRELOC_DEFAULT_VOCABULARY}
  COMMAND vireloc_train_default_vocabulary --out ${VIRELOC_DEFAULT_VOCABULARY}
    --format-version ${VIRELOC_VOCAB_FORMAT_VERSION} ${VIRELOC_VOCAB_ARGS} ${VIRELOC_VOCAB_FOLDERS}
  DEPENDS ${PROJECT_BINARY_DIR}/vocabulary/orb_k10_l5.recipe
  COMMENT "Training the default ORB vocabulary (only when missing or its recipe changed)"
  VERBATIM)
add_custom_target(vireloc_default_vocabulary ALL DEPENDS ${VIRELOC_DEFAULT_VOCABULARY})
# Everything that links the map (tests, benches, CLI) finds the vocabulary built.
add_dependencies(vireloc_map vireloc_default_vocabulary)
target_compile_definitions(vireloc_map PUBLIC
  VIRELOC_DEFAULT_VOCABULARY_PATH="${VIRELOC_DEFAULT_VOCABULARY}")

# The umbrella target a robot links.
add_library(vireloc INTERFACE)
target_link_libraries(vireloc INTERFACE vireloc_core vireloc_points vireloc_objects
  vireloc_planning vireloc_map)
add_library(vireloc::vireloc ALIAS vireloc)

install(DIRECTORY include/vireloc DESTINATION include)
install(TARGETS vireloc_core vireloc_points vireloc_objects vireloc_planning vireloc_map
  ARCHIVE DESTINATION lib)
