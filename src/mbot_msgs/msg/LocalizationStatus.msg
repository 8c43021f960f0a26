# State of Monte Carlo localization or SLAM (topic `localization_status`, latched; published
# on every change and with each pose estimate).
uint8 UNINITIALIZED=0       # no map or no initial pose yet
uint8 GLOBAL=1              # global localization: particles spread, not converged
uint8 LOCALIZED=2           # converged: the estimate is trusted
uint8 LOST=3                # the fit dropped: the estimate is not trusted

Header header
uint8 state                 # one of the constants above
string state_name           # "uninitialized", "global", "localized", "lost"
float32 fit                 # sensor fit of the last update, [0, 1] (per-beam log-likelihood scaled)
float32 fit_mean            # its long-run mean, [0, 1] (0 before it exists)
uint32 particles            # particles in the filter [count]
