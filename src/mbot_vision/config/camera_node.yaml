# Parameters of camera_node (private namespace). Every value is the default.
device: '0'                # V4L2 device index or /dev/videoN path, or a video file / image sequence (frame_%04d.png) to replay; quoted: a string
calibration_file: ''       # camera_calibration YAML; empty: uncalibrated (camera_info all zeros but the size; launch/camera.launch passes config/camera_calibration.yaml)
width: 640                 # frame width requested from a device, >= 0 [px] (0: the device's default)
height: 480                # frame height requested from a device, >= 0 [px] (0: the device's default)
fps: 30.0                  # frame rate requested from a device, and a file's replay rate, >= 0 [Hz] (0: the device's / file's own)
fourcc: ''                 # pixel format requested from a device (MJPG, YUYV, ...); empty: the device's default
frame_id: camera_optical   # frame_id of image_raw and camera_info (mbot_bringup's URDF: camera_link -> camera_optical)
reopen_period: 2.0         # a source that cannot be opened or stops delivering frames is reopened this often, > 0 [s]
scale_calibration: false   # frames of another size than the calibration's: scale K and P if the aspect ratio agrees (else dropped)
