# Every public and protected member of the public API has a doc comment with
# its @param, @return and @throws: javadoc -Xdoclint:all turns each gap into
# a warning, -Werror into a failure. -DJAVADOC= -DSRC= -DWORK_DIR=
cmake_minimum_required(VERSION 3.16)
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${JAVADOC} -Xdoclint:all -Werror -quiet -Xmaxwarns 10000
                        -d ${WORK_DIR} -sourcepath ${SRC} javax.microedition.m3g
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL "(warning|error): [^\n]*" gaps "${out}${err}")
  list(LENGTH gaps n)
  message(FATAL_ERROR "javadoc -Xdoclint:all: ${n} problems:\n${out}\n${err}")
endif()
message(STATUS "javax.microedition.m3g: doclint clean")
