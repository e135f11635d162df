# walk_fastddsgen(NAME IDL GEN_DIR): the fastddsgen type support of IDL, generated at build time into
# GEN_DIR (never committed); appends its sources to GEN_SOURCES and its headers to GEN_HEADERS in the
# caller's scope. Used by interfaces/CMakeLists.txt and by the fuzz project (tests/fuzz).
function(walk_fastddsgen name idl gen)
  add_custom_command(
    OUTPUT ${gen}/${name}.cxx ${gen}/${name}PubSubTypes.cxx ${gen}/${name}.h ${gen}/${name}PubSubTypes.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
    COMMAND ${FASTDDSGEN} -replace -d ${gen} ${idl}
    DEPENDS ${idl}
    COMMENT "fastddsgen ${name}.idl")
  set(GEN_SOURCES ${GEN_SOURCES} ${gen}/${name}.cxx ${gen}/${name}PubSubTypes.cxx PARENT_SCOPE)
  set(GEN_HEADERS ${GEN_HEADERS} ${gen}/${name}.h ${gen}/${name}PubSubTypes.h PARENT_SCOPE)
endfunction()
