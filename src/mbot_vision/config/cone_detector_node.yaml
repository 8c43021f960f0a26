# Parameters of cone_detector_node (private namespace). Every value is the default.
colours_file: ''               # HSV ranges per colour (config/cone_colours.yaml format); empty: the shipped config/cone_colours.yaml
cone_height: 0.15              # apex above the floor, > 0 [m]
cone_radius: 0.05              # base radius, > 0 [m]
morph_kernel: 3                # side of the opening/closing structuring element, 0: none [px]
min_area: 40                   # smallest blob area [px]
min_height_px: 10              # smallest blob height [px]
border_margin: 2               # blobs this close to the image border are truncated and dropped [px]
aspect_min: 0.6                # blob height / width, lower limit
aspect_max: 4.0                # blob height / width, upper limit
taper_max: 0.75                # width at 25 % from the top / width at 80 %, upper limit (a cone narrows)
symmetry_min: 0.75            # smaller / larger slope of the left and right edges, lower limit (an edge cut by an occluder is straight)
fill_min: 0.3                  # blob area / bounding-box area, lower limit (a cone fills about 0.55)
fill_max: 0.82                 # blob area / bounding-box area, upper limit (a rectangle fills 1)
range_agreement: 0.25          # largest relative difference between the range from the apparent height and from the floor contact
max_range: 3.0                 # detections further away are dropped [m]
use_scan: true                 # cross-check each detection with the scan nearest in time
scan_max_age: 0.15             # a scan further than this from the image stamp is not used [s]
occlusion_margin: 0.15         # a detection whose bearing has a lidar return this much closer than the cone is dropped (it would be hidden) [m]
fuse_tolerance: 0.15           # a lidar return this close to the cone's surface (cones taller than the laser) replaces the camera range [m]
merge_radius: 0.3              # a sighting this close to a cluster of its colour joins it [m]
outlier_gate: 0.12             # sightings further from the cluster's weighted median are left out [m]
min_sightings: 2               # sightings before a cone is reported, >= 1
sigma_base: 0.02               # position noise of a sighting at zero range, > 0 [m]
sigma_per_m: 0.04              # growth of the position noise with the range, >= 0 [m/m]
cones_file: cones.yaml         # where `save_cones` writes the cones (relative: to the node's cwd)
map_frame: map                 # frame of the cone positions
base_frame: base_link          # the robot frame (floor at z = 0)
tf_timeout: 0.1                # wait this long for the transforms at the image stamp [s]
publish_rate: 2.0              # rate of `cones` and `cone_markers`, > 0 [Hz]
# onnx_model: (unset)  # a YOLO-format ONNX model; unset: colour segmentation
onnx_labels: [red, orange, yellow, green, blue, violet] # the model's class names in order (cone colours)
onnx_input_size: 640           # the model's square input size [px]
onnx_confidence: 0.25          # confidence threshold of the model's boxes
onnx_nms: 0.45                 # IoU threshold of the non-maximum suppression
