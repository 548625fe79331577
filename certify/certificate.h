// The certificate delivered with a mesh (OUT.certificate.json): what was
// meshed (the input file's SHA-256), how (parameters, the lambda reached),
// what was delivered (the mesh file's SHA-256) and the verdict and figures of
// every independent check on the delivered file. `delpsc verify IN MESH
// --certificate C` judges the files again and fails on any difference.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "certify/certify.h"

namespace delpsc {

inline constexpr const char* kCertificateFormat = "delpsc-certificate";

// `parameters`: what the user asked for (lambda or lambda_rel, rho, ...).
nlohmann::json make_certificate(const std::string& input_path, const std::string& mesh_path,
                                const nlohmann::json& parameters, const CertifyResult& result);

// Every difference between the certificate and the files as they are now,
// judged afresh (`fresh`): hashes, the set of checks, each check's verdict,
// finding count and figures (times left out). Empty when they agree.
std::vector<std::string> certificate_differences(const nlohmann::json& certificate, const std::string& input_path,
                                                 const std::string& mesh_path, const VerifyReport& fresh);

// The checks a certificate judged, in its order (to judge the files again
// with the same ones). Throws InputError("certificate-format") when the
// file is not a certificate.
std::vector<std::string> certificate_checks(const nlohmann::json& certificate);

}  // namespace delpsc
