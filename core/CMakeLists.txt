# core/: one static library per folder, no GL and no UI. The folders depend on one another in one
# direction only, and the compiler enforces it: a library's headers are reachable only through
# its own include folder, which holds one link, <folder> -> core/<folder>. So "bugs/world.h"
# resolves in code that links motionlab_bugs (or a library that does) and nowhere else, and
# motion code that included it would not compile. tests/layout checks that this holds.
#
#   text    numbers, JSON paths, field errors as text    (nothing of ours)
#   math    types, quaternions, poses, SE(3), parallel   (GLM, OpenMP)
#   motion  key poses, screws, subdivision, analysis     <- math, text
#   bugs    the walking-bug world                        <- math, text
#   geometry meshes, shapes, OBJ files, contact, sweeps, Twister <- motion (tinyobjloader,
#            OpenVDB inside)
#   preset  the file format of motion, bugs and the view <- motion, bugs, geometry
#   drive   paths and recordings that steer bugs         <- bugs, motion
#
#   export  glTF and CSV of motions and bug worlds   <- preset, drive (tinygltf inside)

set(MOTIONLAB_CORE_INCLUDE_ROOT ${CMAKE_CURRENT_BINARY_DIR}/include)

# motionlab_<folder>: the sources of core/<folder>, its include folder, and the libraries it may
# use (PUBLIC: what its headers include; PRIVATE_DEPENDS: only its sources).
function(motionlab_core_library folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  set(target motionlab_${folder})
  set(include_dir ${MOTIONLAB_CORE_INCLUDE_ROOT}/${folder})
  file(MAKE_DIRECTORY ${include_dir})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${include_dir}/${folder} SYMBOLIC)
  list(TRANSFORM ARG_SOURCES PREPEND ${folder}/)
  add_library(${target} STATIC ${ARG_SOURCES})
  target_include_directories(${target} PUBLIC ${include_dir})
  target_link_libraries(${target}
    PUBLIC ${ARG_DEPENDS}
    PRIVATE ${ARG_PRIVATE_DEPENDS} motionlab_options)
  set_property(GLOBAL APPEND PROPERTY MOTIONLAB_CORE_LIBRARIES ${target})
endfunction()

motionlab_core_library(text
  SOURCES format.cpp
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

motionlab_core_library(math
  SOURCES pose.cpp quaternion.cpp rigid.cpp
  DEPENDS glm::glm OpenMP::OpenMP_CXX)

motionlab_core_library(motion
  SOURCES spec.cpp screw.cpp decoupled.cpp polyscrew.cpp polytwist.cpp subdivision.cpp motion.cpp
          timing.cpp analysis.cpp limits.cpp
  DEPENDS motionlab_math motionlab_text)

motionlab_core_library(bugs
  SOURCES spec.cpp world.cpp make_world.cpp hash.cpp random_world.cpp grid.cpp behaviors.cpp
          gait.cpp ring.cpp step.cpp
  DEPENDS motionlab_math motionlab_text)

motionlab_core_library(geometry
  SOURCES mesh.cpp shape.cpp obj_file.cpp contact.cpp helix_roots.cpp edge_roots.cpp
          obstacle_bvh.cpp triangle_tests.cpp sweep.cpp sweep_vdb.cpp twister.cpp
  DEPENDS motionlab_motion motionlab_text
  PRIVATE_DEPENDS tinyobjloader::tinyobjloader_double ${OPENVDB_LIBRARY} ${TBB_LIBRARY}
                  ${IMATH_LIBRARY})

motionlab_core_library(preset
  SOURCES diagnostic.cpp preset.cpp motion_section.cpp bugs_section.cpp view.cpp view_section.cpp
          json.cpp json_reader.cpp file.cpp atomic_file.cpp scene_section.cpp scene_meshes.cpp
          twister_section.cpp
  DEPENDS motionlab_motion motionlab_bugs motionlab_geometry
  PRIVATE_DEPENDS motionlab_text nlohmann_json::nlohmann_json)

motionlab_core_library(drive
  SOURCES drive.cpp
  DEPENDS motionlab_bugs motionlab_motion)

# tinygltf's implementation is compiled into gltf.cpp (TINYGLTF_IMPLEMENTATION): only its headers
# are taken from the package, not its shared library.
motionlab_core_library(export
  SOURCES export.cpp bake.cpp gltf.cpp csv.cpp
  DEPENDS motionlab_preset motionlab_drive
  PRIVATE_DEPENDS motionlab_text nlohmann_json::nlohmann_json)
target_include_directories(motionlab_export SYSTEM PRIVATE
  $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
