# mcl_node parameters (private, ~name). Every value here is the default.
# --- node ---
map_file: ""                # map file (map_server .yaml or BotLab .map); "" = subscribe to the `map` topic
global_frame: map           # frame of the map and the pose
odom_frame: odom            # odometry frame (tf odom -> base_link from the odometry node)
base_frame: base_link       # robot frame
transform_tolerance: 0.1    # [s] map -> odom is stamped scan time + this, so consumers can look up "now"; [0, 10]
tf_timeout: 0.5             # [s] a scan waits at most this long after its last beam for odom -> base_link there (ROS time); [0, 5]
use_initial_pose: true      # true: start around initial_pose_*; false: global localization at start
initial_pose_x: 0.0         # [m]
initial_pose_y: 0.0         # [m]
initial_pose_a: 0.0         # [rad]
initial_std_xy: 0.05        # [m] std of the initial cloud in x and y; >= 0
initial_std_theta: 0.05     # [rad] std of the initial cloud heading; >= 0
cloud_every: 1              # publish particlecloud every n sensor updates; >= 1
time_jump_tolerance: 1.0    # [s] a scan older than the previous one by more than this resets the filter; > 0
# --- particle filter ---
num_particles: 1000         # tracking particle count; [1, 1000000]
global_particles: 5000      # particle count during global localization; [num_particles, 1000000]
resample_ess_fraction: 0.5  # resample when the effective sample size < this * N; (0, 1]
alpha_slow: 0.001           # augmented MCL slow average rate; [0, 1), < alpha_fast; 0 disables recovery
alpha_fast: 0.1             # augmented MCL fast average rate; [0, 1]
max_injection: 0.1          # largest fraction of particles replaced by random ones per resampling; [0, 1]
refine_keep: 10             # global localization refinement: best particles kept; >= 0 (0 = off)
refine_spawn: 25            # new particles spawned around each kept one; >= 0
refine_xy: 0.05             # [m] spawn offset half-width in x and y; >= 0
refine_heading: 3.14159265358979  # [rad] spawn heading half-width; >= 0
global_seed: true           # global start: seed around the best poses of a branch-and-bound scan match over the whole map (false: uniform particles only)
global_seed_std_xy: 0.1     # [m] std of the particles around each candidate; > 0
global_seed_std_theta: 0.05 # [rad] ... in heading; > 0
global_candidates: 20       # distinct candidate poses kept (1 m / 20 deg apart, within 0.7 x the best score); >= 1
global_match_sigma: 0.15    # [m] width of the scan match's hit score exp(-d^2 / 2 sigma^2); > 0
global_likelihood_scale: 0.1 # while global, each scan's log-likelihood is multiplied by this (look-alike places survive until the data tells them apart); (0, 1]
localized_std_xy: 0.10      # [m] localized when the estimate's x and y std are below this; > 0
localized_std_theta: 0.15   # [rad] ... and its heading std is below this; > 0
localized_cluster_weight: 0.6  # ... and the dominant cluster holds more than this weight fraction; (0, 1]
lost_fast_slow_ratio: 0.5   # ... and w_fast / w_slow is at least this; [0, 1]
lost_fit_drop: 0.1          # ... and the update's fit (posterior-weighted per-beam log-likelihood scaled to [0, 1]) is not more than this below its long-run mean; [0, 1], 1 = off
lost_mean_fit_drop: 0.03    # ... and the fit's fast average (alpha_fast) is not more than this below it; [0, 1], 1 = off
lost_fit_sigmas: 4.0        # both margins are at least this many long-run std of the fit (one update: twice as many); >= 0
lost_hold_time: 1.0         # [s] a localized filter reports lost when the fast average stays below its margin this long (or one update drops below its own); >= 0
lost_long_sigmas: 2.0       # ... or when the fast average stays more than this many long-run std below the mean ...; >= 0
lost_long_time: 10.0        # [s] ... for this long; > 0
recovery_radius: 1.0        # [m] lost: random particles around the estimate at the moment it got lost, in a disc of this radius; 0 = the whole map; >= 0
recovery_growth: 0.5        # [m/s] ... growing this fast while lost; >= 0
recovery_delay: 3.0         # [s] ... starting this long after the filter got lost; >= 0
global_confirm_travel: 1.0  # [m] a global start reports localized once the cloud stayed tight over this much travel (turns: 0.5 m per rad); >= 0
seed: 1                     # random seed; 0 = from std::random_device
cluster_cell_size: 0.25     # [m] xy bin of the dominant-cluster search; > 0
# --- KLD-adaptive particle count while tracking (Fox 2003) ---
kld_sampling: false         # true: each resampling draws until the KLD bound for the occupied bins is met
kld_epsilon: 0.05           # KL divergence bound; > 0
kld_z: 2.326                # upper standard normal quantile (1 - delta = 0.99); > 0
kld_bin_xy: 0.1             # [m] bin size in x and y; > 0
kld_bin_theta: 0.1745       # [rad] heading bin (10 deg); > 0
min_particles: 100          # KLD lower limit; [1, max_particles]
max_particles: 5000         # KLD upper limit; [min_particles, 1000000]
# --- action model (odometry rot1-trans-rot2) ---
k1: 0.002                   # [rad^2/rad] rotation noise variance per radian turned; >= 0
k2: 0.025                   # [m^2/m] translation noise variance per metre driven; >= 0
rot_floor: 0.002            # [rad] std added to each rotation noise; >= 0
trans_floor: 0.001          # [m] std added to the translation noise; >= 0
cross_terms: false          # also rotation noise from translation and translation noise from rotation
k_rot_from_trans: 0.01      # [rad^2/m] cross term; >= 0
k_trans_from_rot: 0.0005    # [m^2/rad] cross term; >= 0
min_trans: 0.0025           # [m] no filter update below this translation ...
min_rot: 0.02               # [rad] ... and this rotation
# --- sensor model ---
sensor_model: likelihood    # likelihood (likelihood field) or beam (the report's ray-cast beam model)
beam_stride: 0              # use every n-th beam; >= 1; 0 = from the laser: max(1, round(beams / 90))
max_range: 0.0              # [m] usable range; longer and +Inf beams are max-range readings; > 0; 0 = from the laser: min(range_max, 15)
use_max_range: true         # score max-range readings (false: drop them)
sigma_hit: 0.0              # [m] likelihood field: std of the hit Gaussian; > 0; 0 = max(0.6 x map resolution, 0.02)
z_hit: 0.9                  # likelihood field: weight of the hit term; [0, 1]
z_rand: 0.1                 # likelihood field: weight of the uniform term; [0, 1]
z_max: 0.05                 # likelihood field: weight of the max-range term; [0, 1]
field_max_distance: 1.0     # [m] distance field cap; > 0
beam_on_tolerance: 0.05     # [m] beam model: a ray ends "on" the first obstacle within this; > 0
beam_z_on: 2.0              # beam model: log score log(NormalPdf(z)) with this z for "on"; >= 0
beam_z_before: 8.0          # beam model: z for a ray ending before the obstacle; >= beam_z_on
beam_z_after: 12.0          # beam model: z for a ray passing the obstacle; >= beam_z_on
log_likelihood_scale: 1.0   # every log-likelihood is multiplied by this (tempering); (0, 1]
