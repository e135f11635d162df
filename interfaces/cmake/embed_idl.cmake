# Writes a C++ source defining walk::msg::idl_text() as the content of the IDL file.
file(READ ${IDL} text)
file(WRITE ${OUT} "#include \"walk_interfaces/idl_text.hpp\"\nnamespace walk::msg {\nconst char* idl_text() {\n  return R\"walkidl(${text})walkidl\";\n}\n}  // namespace walk::msg\n")
