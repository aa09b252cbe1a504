# Copies m3g.jar and m3g-demo.jar alone into an empty folder (no libm3gjni
# beside them) and runs the demo with no java.library.path.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
file(COPY ${M3G_JAR} ${DEMO_JAR} DESTINATION ${WORK_DIR})
file(GLOB _libs ${WORK_DIR}/*m3gjni*)
if(_libs)
  message(FATAL_ERROR "test setup: a library sits beside the copied jar: ${_libs}")
endif()
execute_process(COMMAND ${JAVA} -jar ${WORK_DIR}/m3g-demo.jar
                WORKING_DIRECTORY ${WORK_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "demo failed (${rc}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "t=1000 animate=")
  message(FATAL_ERROR "demo output incomplete:\n${out}\n${err}")
endif()
message(STATUS "standalone jar OK:\n${out}")
