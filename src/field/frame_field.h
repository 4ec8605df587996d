// Frame-field storage: one contiguous array, 4 doubles per face
// (Re alpha, Im alpha, Re beta, Im beta) in the face's local complex frame. Ceres uses
// the 4-blocks as parameter blocks directly (paper §5 "Variables").
#ifndef IPVF_FIELD_FRAME_FIELD_H_
#define IPVF_FIELD_FRAME_FIELD_H_

#include <glog/logging.h>

#include <complex>
#include <vector>

#include "common/edge_constants.h"

namespace ipvf {

class FrameField {
 public:
  FrameField() = default;
  explicit FrameField(int num_faces) : z_(static_cast<size_t>(num_faces) * kFaceBlockSize, 0.0) {}

  int num_faces() const { return static_cast<int>(z_.size() / kFaceBlockSize); }
  double* face(int f) {
    DCHECK(f >= 0 && f < num_faces()) << "face " << f << " of " << num_faces();
    return z_.data() + static_cast<size_t>(f) * kFaceBlockSize;
  }
  const double* face(int f) const {
    DCHECK(f >= 0 && f < num_faces()) << "face " << f << " of " << num_faces();
    return z_.data() + static_cast<size_t>(f) * kFaceBlockSize;
  }
  std::complex<double> alpha(int f) const { return {face(f)[0], face(f)[1]}; }
  std::complex<double> beta(int f) const { return {face(f)[2], face(f)[3]}; }
  void set(int f, std::complex<double> alpha, std::complex<double> beta) {
    double* z = face(f);
    z[0] = alpha.real();
    z[1] = alpha.imag();
    z[2] = beta.real();
    z[3] = beta.imag();
  }
  // Im(beta conj(alpha)), Eq. 15: > 0 means counter-clockwise order alpha, beta, -alpha, -beta.
  double orientation(int f) const { return face(f)[3] * face(f)[0] - face(f)[2] * face(f)[1]; }
  // Mean of |alpha| and |beta| over all faces.
  double MeanLength() const;
  void Scale(double s) {
    for (double& v : z_) v *= s;
  }
  std::vector<double>& data() { return z_; }
  const std::vector<double>& data() const { return z_; }

 private:
  std::vector<double> z_;
};

// A 6-field stored in a FrameField (docs/n_polyvectors.md): its two unknowns alpha and beta, and
// gamma = -alpha - beta. Its vectors in counter-clockwise order (Lemma 2) are
// V = (alpha, -gamma, beta, -alpha, gamma, -beta); j in [0, 6).
inline std::complex<double> SixFieldVector(const FrameField& field, int f, int j) {
  const std::complex<double> a = field.alpha(f), b = field.beta(f);
  const std::complex<double> v[3] = {a, a + b, b};  // -gamma = alpha + beta
  return j < 3 ? v[j] : -v[j - 3];
}

// The lengths |alpha|, |beta| of a field: their mean over all faces, over the faces marked in
// `constrained` (0 when none is; `constrained` may be empty), and their coefficient of variation
// (standard deviation / mean) over all faces. The constrained faces' length against the mean says
// how far the free faces have shrunk or grown from the constraints (docs/paper_notes.md item 6).
struct LengthStats {
  double mean = 0.0, constrained_mean = 0.0, cv = 0.0;
};
LengthStats FieldLengthStats(const FrameField& field, const std::vector<bool>& constrained);

}  // namespace ipvf

#endif  // IPVF_FIELD_FRAME_FIELD_H_
