# Opens the viewer for a few frames under Xvfb and checks it wrote a screenshot
# that is not one flat colour (the scene and the panel are in it).
file(REMOVE ${OUTPUT})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" ${DOVETAIL} view ${SCENE}
                        --frames 3 --screenshot ${OUTPUT}
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "viewer exited with ${result}: ${out} ${err}")
endif()
if(NOT EXISTS ${OUTPUT})
  message(FATAL_ERROR "no screenshot written")
endif()
file(SIZE ${OUTPUT} size)
# A flat 400x400 PNG compresses to about 1 KB; the scene with its panel to far more.
if(size LESS 20000)
  message(FATAL_ERROR "screenshot is ${size} bytes: nearly empty")
endif()
