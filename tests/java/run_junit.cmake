# Runs one JUnit class under -Xcheck:jni and fails on a test failure or on
# any JNI misuse the JVM reports (these are warnings only, by default).
# M3G_CONVERT (may be empty): the m3g-convert tool, as -Dm3g.convert.
execute_process(COMMAND ${JAVA} -Xcheck:jni -Dm3g.api=${M3G_API} -Dm3g.convert=${M3G_CONVERT} -cp ${CLASSPATH} org.junit.runner.JUnitCore ${CLASS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${CLASS}: JUnit failed (exit ${rc})")
endif()
if("${out}${err}" MATCHES "(WARNING|FATAL ERROR) in native method")
  message(FATAL_ERROR "${CLASS}: the JVM reported JNI misuse (-Xcheck:jni)")
endif()
