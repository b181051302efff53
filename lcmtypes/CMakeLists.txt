# Message contract: C++ headers and a Java jar (for lcm-spy) generated from the .lcm files.
file(GLOB LCM_FILES ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(CPP_OUT "")
foreach(f ${LCM_FILES})
  get_filename_component(n ${f} NAME_WE)
  list(APPEND CPP_OUT ${GEN_DIR}/davil/${n}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${CPP_OUT}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GEN_DIR}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${GEN_DIR} ${LCM_FILES}
  DEPENDS ${LCM_FILES}
  COMMENT "lcm-gen (C++)")
add_custom_target(davil_lcmtypes_cpp DEPENDS ${CPP_OUT})

set(JAVA_DIR ${CMAKE_CURRENT_BINARY_DIR}/java)
set(TYPES_JAR ${CMAKE_BINARY_DIR}/davil_lcmtypes.jar)
set(LCM_JAR /usr/share/java/lcm.jar)
add_custom_command(
  OUTPUT ${TYPES_JAR}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${JAVA_DIR}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${JAVA_DIR}/src ${JAVA_DIR}/classes
  COMMAND ${LCM_GEN} --java --jpath ${JAVA_DIR}/src ${LCM_FILES}
  COMMAND sh -c "${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${JAVA_DIR}/classes ${JAVA_DIR}/src/davil/*.java"
  COMMAND ${Java_JAR_EXECUTABLE} cf ${TYPES_JAR} -C ${JAVA_DIR}/classes .
  DEPENDS ${LCM_FILES}
  COMMENT "lcm-gen (Java) and davil_lcmtypes.jar")
add_custom_target(davil_lcmtypes_jar ALL DEPENDS ${TYPES_JAR})

add_library(davil_lcmtypes INTERFACE)
add_dependencies(davil_lcmtypes davil_lcmtypes_cpp)
target_include_directories(davil_lcmtypes SYSTEM INTERFACE ${GEN_DIR})
target_link_libraries(davil_lcmtypes INTERFACE ${LCM_LIBRARY})
# lcm-gen's code reads and writes doubles through int64_t pointers (lcm_coretypes.h), which C++'s
# aliasing rules forbid: at -O2 GCC 12 keeps a value-initialised message's zeros instead of the
# decoded doubles (tests/test_log_trace.cc). Everything that includes the message headers opts out.
target_compile_options(davil_lcmtypes INTERFACE -fno-strict-aliasing)

