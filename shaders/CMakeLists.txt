# GLSL -> SPIR-V at build time with glslangValidator, embedded as C arrays in generated headers
# (never committed; binaries do not depend on the working directory). The depfile makes every
# shader rebuild when a header it includes changes.
set(LIKENESS_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(LIKENESS_SHADER_SOURCES motion_model.comp face.vert face.frag)
list(APPEND LIKENESS_SHADER_SOURCES warp.vert warp.frag)  # the projector warp pass (engine/warp_pass)
list(APPEND LIKENESS_SHADER_SOURCES warp_face_space.vert)  # the avatar in face space for it (engine/avatar_renderer)
list(APPEND LIKENESS_SHADER_SOURCES camera_view.vert camera_view.frag camera_view_shadow.frag)  # engine/camera_view_pass
# The avatar's passes (engine/avatar_renderer.h).
list(APPEND LIKENESS_SHADER_SOURCES eyeball.vert eyeball.frag mouth.vert mouth.frag composite.vert composite.frag
  layer_over.frag)
list(APPEND LIKENESS_SHADER_SOURCES fxaa.frag)  # post-process anti-aliasing (engine/fxaa_pass)

set(generated_headers)
foreach(source IN LISTS LIKENESS_SHADER_SOURCES)
  string(REPLACE "." "_" symbol ${source})
  set(out ${LIKENESS_SHADER_OUT}/shaders/${symbol}.spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${LIKENESS_SHADER_OUT}/shaders
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 -I${CMAKE_CURRENT_SOURCE_DIR}
            --depfile ${out}.d --vn likeness_spirv_${symbol} -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPFILE ${out}.d
    COMMENT "glslang ${source}"
    VERBATIM)
  list(APPEND generated_headers ${out})
endforeach()

add_custom_target(likeness_shaders_spirv DEPENDS ${generated_headers})
add_library(likeness_shaders INTERFACE)
add_dependencies(likeness_shaders likeness_shaders_spirv)
target_include_directories(likeness_shaders INTERFACE ${LIKENESS_SHADER_OUT} ${CMAKE_CURRENT_SOURCE_DIR})
