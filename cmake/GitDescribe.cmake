# Run at every build (cmake -P): writes OUTPUT, the definition of littoral::kGitDescribe, from
# `git describe --always --dirty --tags` of SOURCE_DIR ("unknown" outside a git checkout), and
# rewrites it only when the description changed, so that an unchanged tree rebuilds nothing.
set(describe "unknown")
if(GIT_EXECUTABLE AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --tags
                  WORKING_DIRECTORY "${SOURCE_DIR}"
                  OUTPUT_VARIABLE out OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE result ERROR_QUIET)
  if(result EQUAL 0 AND NOT out STREQUAL "")
    set(describe "${out}")
  endif()
endif()
set(text "// Generated at build time by cmake/GitDescribe.cmake.\n#include \"core/version.hpp\"\n\nnamespace littoral {\nconst char* const kGitDescribe = \"${describe}\";\n}  // namespace littoral\n")
set(old "")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
