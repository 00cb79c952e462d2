# Installs the validation packages into the build folder: cmake -DNPM=... -DDIR=... -DSTAMP=... -P npm_ci.cmake
# A failed install (no network, no npm) is a warning, not a build error: the
# validation tests then skip, or fail under CI=true, with the reason.
execute_process(COMMAND ${NPM} ci --prefix ${DIR} --no-audit --no-fund --loglevel=error
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(result EQUAL 0)
  file(TOUCH ${STAMP})
else()
  file(REMOVE ${STAMP})
  message(WARNING "npm ci in ${DIR} failed (${result}); the glTF validation tests cannot run:\n${output}")
endif()
