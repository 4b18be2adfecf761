# build/lantern-blender-addon.zip: the add-on package with liblantern.so.1
# in lantern/lib/ (where _lib.py looks first); its own dependencies (Embree,
# TBB, OpenImageIO) come from the system, as on the machine that built it.
set(ADDON_STAGE ${CMAKE_BINARY_DIR}/addon_stage)
set(ADDON_ZIP ${CMAKE_BINARY_DIR}/lantern-blender-addon.zip)
file(GLOB ADDON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lantern/*.py)
add_custom_command(
  OUTPUT ${ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${ADDON_STAGE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ADDON_STAGE}/lantern/lib
  COMMAND ${CMAKE_COMMAND} -E copy ${ADDON_SOURCES} ${ADDON_STAGE}/lantern/
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:lantern> ${ADDON_STAGE}/lantern/lib/liblantern.so.1
  COMMAND ${CMAKE_COMMAND} -E rm -f ${ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E chdir ${ADDON_STAGE} ${CMAKE_COMMAND} -E tar cf ${ADDON_ZIP} --format=zip lantern
  DEPENDS lantern ${ADDON_SOURCES}
  COMMENT "Packaging the Blender add-on")
add_custom_target(blender_addon ALL DEPENDS ${ADDON_ZIP})

# build/lantern-blender-extension.zip: the same files as a Blender 4.2+
# extension, blender_manifest.toml at the package's root.
set(EXTENSION_STAGE ${CMAKE_BINARY_DIR}/extension_stage)
set(EXTENSION_ZIP ${CMAKE_BINARY_DIR}/lantern-blender-extension.zip)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/blender_manifest.toml.in ${CMAKE_CURRENT_BINARY_DIR}/blender_manifest.toml @ONLY)
add_custom_command(
  OUTPUT ${EXTENSION_ZIP}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${EXTENSION_STAGE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${EXTENSION_STAGE}/lib
  COMMAND ${CMAKE_COMMAND} -E copy ${ADDON_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/blender_manifest.toml ${EXTENSION_STAGE}/
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:lantern> ${EXTENSION_STAGE}/lib/liblantern.so.1
  COMMAND ${CMAKE_COMMAND} -E rm -f ${EXTENSION_ZIP}
  COMMAND ${CMAKE_COMMAND} -E chdir ${EXTENSION_STAGE} ${CMAKE_COMMAND} -E tar cf ${EXTENSION_ZIP} --format=zip .
  DEPENDS lantern ${ADDON_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/blender_manifest.toml
  COMMENT "Packaging the Blender extension")
add_custom_target(blender_extension ALL DEPENDS ${EXTENSION_ZIP})
