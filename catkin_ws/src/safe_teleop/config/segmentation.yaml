# segmentation_node parameters (private ~ namespace). Loaded by launch/segmentation.launch.
# Topics: TIAGo's xtion defaults; the pybullet twin publishes the same names.
rgb_topic: /xtion/rgb/image_raw                         # sensor_msgs/Image, rgb8/bgr8
cloud_topic: /xtion/depth_registered/points             # sensor_msgs/PointCloud2, organized, registered to the RGB image, m
depth_topic: /xtion/depth_registered/image_raw          # sensor_msgs/Image, 32FC1 (m) or 16UC1 (mm), fallback when no cloud
camera_info_topic: /xtion/depth_registered/camera_info  # sensor_msgs/CameraInfo of the depth image (K in px)
input: auto                    # cloud | depth | auto (auto: the newest synchronized frame of either)
segmentation_topic: /sim/segmentation                   # oracle only: sensor_msgs/Image 32SC1, body id per pixel, -1 background
objects_topic: /sim/objects    # oracle only: std_msgs/String (latched) JSON [{"id": int, "name": str, "description": str}]
command_topic: /safe_teleop/obstacle_command            # safe_teleop_msgs/ObstacleCommand (enable = phrases to ground)
output_topic: /safe_teleop/segmented_objects            # safe_teleop_msgs/SegmentedObjectArray (camera frame)
sync_slop_s: 0.05              # s, largest stamp difference of one synchronized frame
sync_queue: 10                 # messages per topic kept by the synchronizer (count)
max_frame_age_s: 5.0           # s, reject a command when the newest frame is older than this (0: no limit)

grounding:
  backend: pixels              # pixels (no weights: plane, segments, colour/shape/place) | oracle (simulation: renderer segmentation, diagnosis only) | transformers (Grounding DINO + SAM)
  detector_model: IDEA-Research/grounding-dino-tiny    # hub id (local HF cache only) or local directory
  mask_model: facebook/sam-vit-base                    # SAM hub id or directory (sam2: e.g. facebook/sam2.1-hiera-tiny)
  mask_backend: sam            # sam | sam2 (needs torchvision) | box (the detection box is the mask)
  box_threshold: 0.35          # [0, 1], minimum box confidence
  text_threshold: 0.25         # [0, 1], minimum token probability of the phrase for a box
  clip_mask_to_box: true       # bool, keep only mask pixels inside the detection box
  min_points: 10               # count, fewer valid 3-D points under the mask = not found
  device: auto                 # auto (CUDA when present) | cpu | cuda
  dtype: float32               # float32 | float16 | bfloat16, model precision on CUDA (CPU: float32)
  local_files_only: true       # bool, never download weights at run time
  warm_up: true                # bool, one dummy inference at start-up
  oracle_min_pixels: 20        # count, the oracle ignores objects showing fewer pixels
  pixels_min_score: 0.5        # [0, 1], pixels: the best segment must fit the phrase this well
  pixels_max_ratio: 0.7        # [0, 1], pixels: the second best must score at most this share of the best (else a tie: not grounded)
