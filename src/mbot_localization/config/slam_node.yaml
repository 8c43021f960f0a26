# slam_node parameters (private, ~name). Every value here is the default.
# --- node ---
global_frame: map           # frame of the map and the pose
odom_frame: odom            # odometry frame (tf odom -> base_link)
base_frame: base_link       # robot frame
map_file: ""                # mode localization_only: the map (map_server .yaml or BotLab .map)
save_path: slam_map.yaml    # save_map writes this map_server YAML + PGM (relative to the node's working directory)
map_publish_rate: 1.0       # [Hz] the latched `map` is republished at most this often when it changed; (0, 100]
transform_tolerance: 0.1    # [s] map -> odom is stamped scan time + this; [0, 10]
tf_timeout: 0.5             # [s] a scan waits at most this long after its last beam for odom -> base_link there (ROS time); [0, 5]
time_jump_tolerance: 1.0    # [s] a scan older than the previous one by more than this clears map and filter; > 0
initial_std_xy: 0.05        # [m] set_slam_mode to localization_only with an initial_pose: the particle cloud's spread; [0, 1]
initial_std_theta: 0.05     # [rad] its heading spread; [0, 1]
# --- SLAM ---
mode: full                  # full, mapping_only (poses from tf map -> base_link), localization_only (map_file)
refine: true                # scan-to-map refinement of each estimate (false: the report's design)
refine_iterations: 40       # hill-climbing steps; >= 1
refine_step_xy: 0.02        # [m] initial step; > 0
refine_step_theta: 0.01     # [rad] initial step; > 0
refine_min_step_xy: 0.001   # [m] stop below this step; > 0
field_update_interval: 5    # rebuild the tracking map's likelihood field every n scans between nodes (and at every node); >= 1
map_resolution: 0.05        # [m] map cell size
map_max_range: 0.0          # [m] insertion range (longer beams clear up to it, no hit); 0 = the sensor model's max_range
hit_odds: 3                 # log-odds added at a beam end; [1, 127]
miss_odds: 1                # log-odds removed along a beam; [0, 127]
inf_clears: false           # +Inf beams clear free space up to map_max_range
deskew: true                # per-beam de-skew when inserting
# --- pose graph (mode full) ---
graph: true                 # pose-graph SLAM: local-map front end, loop closures, optimisation (false: one growing map, the report's design)
node_distance: 0.2          # [m] a new graph node after this translation ...; > 0
node_angle: 0.2             # [rad] ... or this rotation; > 0
local_map_nodes: 30         # the tracking map holds every updated scan of the last n nodes; >= 1
local_map_rebuild_nodes: 5  # rebuild the tracking map from those scans every n-th node and after each closure (in between the node's scan is added like any other); >= 1
polish: true                # graph: after the refinement, hill-climb the interpolated score of the hit points on the tracking map (sub-cell)
polish_sigma: 0.05          # [m] width of that score exp(-d^2 / 2 sigma^2); > 0
weak_match_score: 0.3       # a scan whose polished score is below this matched weakly (reported: slam_offline health line, diagnostics); [0, 1]
frontend_odom_fusion: true  # after the polish, directions where the score is flat (its std above frontend_degenerate_std: along a featureless corridor) take odometry's position; the others keep the match's
frontend_degenerate_std: 0.02  # [m] that threshold on the std of the score's covariance (every hit point counted); > 0
polish_step_xy: 0.01        # [m] first polish step (halved down to 2% of a cell); > 0
polish_step_theta: 0.005    # [rad] first polish step in heading; > 0
odom_sigma_xy: 0.02         # [m] std of a node-to-node edge in x and y; > 0
odom_sigma_theta: 0.01      # [rad] std of a node-to-node edge in heading; > 0
odom_sigma_scaled: true     # the two stds are for an edge of node_distance / node_angle; each edge's scale with sqrt of its motion (a turn in place barely bends in x, y)
match_covariance: true      # node-to-node edges also carry the scan match's translation covariance (the score's shape on the tracking map), fused with the odometry stds: stiff across a corridor, soft along it
match_cov_step_xy: 0.02     # [m] grid step of that evaluation; > 0
match_cov_step_theta: 0.005  # [rad] ... in heading; > 0
match_cov_half: 3           # ... on (2 half + 1)^3 poses; >= 1
match_cov_points: 5.0       # a scan counts as this many independent points; > 0
loop_closure: true          # search loop closures
loop_search_radius: 3.0     # [m] older nodes within this of a new node are candidates; > 0
loop_min_path: 5.0          # [m] ... when the robot travelled at least this between them; >= 0
loop_submap_nodes: 30       # the closure's submap: the n candidate nodes nearest the new node; >= 1
loop_every: 1               # try a closure at every n-th node; >= 1
loop_min_score: 0.55        # accept a match whose fine score is at least this; (0, 1]
loop_short_path: 50.0       # [m] a loop shorter than this (path between the two nodes) ...; >= 0
loop_short_min_score: 0.7   # ... needs at least this fine score (a partly overlapping match is biased by cm); [loop_min_score, 1]
loop_sigma_xy: 0.03         # [m] std of a loop edge in x and y; > 0
loop_sigma_theta: 0.01      # [rad] std of a loop edge in heading; > 0
loop_max_chi2: 30.0         # undo a loop edge whose own chi^2 after optimising exceeds this; > 0
loop_max_chi2_increase: 30.0  # ... or that raises the other edges' chi^2 by more than this; > 0
loop_window_base: 0.15      # [m] closure search half-width in x and y ...; >= 0
loop_window_per_m: 0.01     # [m/m] ... plus this per metre travelled between the two nodes, up to loop_window_xy; >= 0
loop_window_sigmas: 0.0     # > 0: instead, this many stds of the two nodes' relative position (compounded along the chain of node edges), at least loop_window_base, up to loop_window_xy; 0 = the linear rule above; >= 0
loop_window_xy: 1.0         # [m] largest closure search half-width in x and y; >= 0
loop_window_theta: 0.35     # [rad] matcher search half-width in heading; >= 0
loop_coarse_sigma: 0.15     # [m] score width of the coarse pass; > 0
loop_fine_sigma: 0.05       # [m] score width of the fine pass and of loop_min_score; > 0
loop_coarse_step_cells: 2   # [cells] translation step of the coarse pass; >= 1
loop_coarse_step_theta: 0.02  # [rad] heading step of the coarse pass; > 0
loop_candidates: 6          # coarse candidates refined by the fine pass; >= 1
loop_max_points: 200        # scan points matched (evenly subsampled); >= 10
loop_ambiguity_distance: 0.3  # [m] a candidate this far from the best ...; >= 0
loop_ambiguity_ratio: 0.95  # ... scoring above this fraction of the best rejects the match; (0, 1]
graph_max_iterations: 20    # Gauss-Newton iterations per optimisation; >= 1
graph_stop_step: 1.0e-05    # [m or rad] stop when the largest update is below this; > 0
loop_cauchy_scale: 3.0      # Cauchy kernel width on a loop edge's normalised error; > 0
# --- particle filter ---
num_particles: 100           # tracking particle count; [1, 1000000]
global_particles: 100        # (unused by SLAM) particle count during global localization; [num_particles, 1000000]
resample_ess_fraction: 0.5  # resample when the effective sample size < this * N; (0, 1]
alpha_slow: 0.0             # augmented MCL slow rate; 0 = no random injection (there is no map to inject into yet)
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
kld_sampling: false         # true: each resampling draws until the KLD bound for the occupied bins is met
kld_epsilon: 0.05           # KL divergence bound; > 0
kld_z: 2.326                # upper standard normal quantile (1 - delta = 0.99); > 0
kld_bin_xy: 0.1             # [m] bin size in x and y; > 0
kld_bin_theta: 0.1745       # [rad] heading bin (10 deg); > 0
min_particles: 100          # KLD lower limit; [1, max_particles]
max_particles: 5000         # KLD upper limit; [min_particles, 1000000]
seed: 1                     # random seed; 0 = from std::random_device
cluster_cell_size: 0.25     # [m] xy bin of the dominant-cluster search; > 0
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
beam_stride: 0              # use every n-th beam; >= 1; 0 = from the laser: max(1, round(1 deg / angle_increment))
max_range: 0.0              # [m] usable range; longer and +Inf beams are max-range readings; 0 = from the laser: min(range_max, 15)
use_max_range: true         # score max-range readings (false: drop them)
sigma_hit: 0.0              # [m] likelihood field: std of the hit Gaussian; 0 = max(0.6 x map_resolution, 0.02)
z_hit: 0.9                  # likelihood field: weight of the hit term; [0, 1]
z_rand: 0.1                 # likelihood field: weight of the uniform term; [0, 1]
z_max: 0.05                 # likelihood field: weight of the max-range term; [0, 1]
field_max_distance: 1.0     # [m] distance field cap; > 0
beam_on_tolerance: 0.05     # [m] beam model: a ray ends "on" the first obstacle within this; > 0
beam_z_on: 2.0              # beam model: log score log(NormalPdf(z)) with this z for "on"; >= 0
beam_z_before: 8.0          # beam model: z for a ray ending before the obstacle; >= beam_z_on
beam_z_after: 12.0          # beam model: z for a ray passing the obstacle; >= beam_z_on
log_likelihood_scale: 1.0   # every log-likelihood is multiplied by this (tempering); (0, 1]
