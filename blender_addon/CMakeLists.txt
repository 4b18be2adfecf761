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
