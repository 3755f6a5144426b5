# Writes the version source (src/version.cpp.in) with the tree's git revision, at every build,
# so that a run's provenance names the code it ran, also after a commit in a configured tree.
# configure_file leaves OUT untouched when nothing changed: no rebuild then.
#   cmake -DSOURCE_DIR=... -DIN=... -DOUT=... -DGIT=... -DPROJECT_VERSION=...
#         -DCMAKE_BUILD_TYPE=... -P git_revision.cmake
set(AIAUV_GIT_REVISION "unknown")
if(GIT)
  execute_process(COMMAND ${GIT} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE _rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _rev)
    set(AIAUV_GIT_REVISION "${_rev}")
  endif()
endif()
configure_file(${IN} ${OUT} @ONLY)
