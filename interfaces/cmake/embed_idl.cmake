# Writes a C++ source defining walk::msg::${FUNCTION}() as the content of the IDL file ${IDL}.
file(READ ${IDL} text)
file(WRITE ${OUT} "#include \"walk_interfaces/idl_text.hpp\"\nnamespace walk::msg {\nconst char* ${FUNCTION}() {\n  return R\"walkidl(${text})walkidl\";\n}\n}  // namespace walk::msg\n")
