# Poses of every fiducial seen in one image, stamped with the image's stamp and frame.
Header header
int32 image_seq
FiducialTransform[] transforms
