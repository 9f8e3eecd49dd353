# /estimator/aoa: the AoA estimate and the AoA selected for the law (wind frame).
std_msgs/Header header
float64 alpha_hat_rad     # complementary-filter estimate (rad)
float64 alpha_used_rad    # what the law flies: the vane, or the estimate when the vane is suspect or failed (rad)
float64 alpha_model_rad   # AoA from the aero database and the measured Nz (rad)
float64 residual_rad      # vane minus estimate (rad)
bool vane_failed          # the vane monitor has declared the vane failed
bool model_ok             # the database AoA is valid this frame
bool vane_suspect         # not declared, but its residual is over the suspect threshold: the law flies the estimate
