# Corners of every fiducial seen in one image.
Header header
int32 image_seq
Fiducial[] fiducials
