# `delpsc mesh --certify`: a mesh delivered with its certificate (mesh, judge
# with verify, refine until certified), and the re-check of a certificate.
# The one place that links the mesher and the checkers together; the mesher
# never includes a verify header. OpenSSL's libcrypto gives SHA-256 (a
# well-kept implementation; a hash is not something to write by hand).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(delpsc_certify certify.cpp certificate.cpp local_refinement.cpp sha256.cpp)
target_include_directories(delpsc_certify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(delpsc_certify PUBLIC delpsc_psc delpsc_mesher delpsc_verify PRIVATE OpenSSL::Crypto)
delpsc_warnings(delpsc_certify)
