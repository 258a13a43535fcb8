# OpenSSL's libcrypto (libssl-dev), for SHA-256 of scene files only.
if(NOT TARGET ext::openssl)
  find_package(OpenSSL REQUIRED COMPONENTS Crypto)
  add_library(ext::openssl INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::openssl INTERFACE OpenSSL::Crypto)
endif()
