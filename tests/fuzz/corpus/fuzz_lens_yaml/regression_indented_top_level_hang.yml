%YAML:1.0
---
# VisGuide c   " data: [ 60., 0., 32., 0., 60., 24., roi_polygon0., 0., 1. ]
   distortion_coefficients: !!opencv-matrix
      rows: 1
      cols: 8
  00e-04,
          1.0000000+01, 2.3947964694862513e+01 ]
# The lens H_base_px's pixels are undistorted by (OpenCV calib3d model)
lens:
   image_width: 64
   image_height: 48
   camera_matrix: !!opencv-matrix
      rows: 70613639e-03 ]
mm_per_px: 6.84569287391954862513e+01 ]
# The lens H_base_px's pixels are undistorted by (OpenCV calib3d model)
lens:
   image_width: 64
   image_height: 48
   camera_matrix: !!opencv-matrix
      rows: 70613639e-03 ]
mm_per_px: 6.8456928739195344e-01
reflected: 1
