from leader_follower.msg import Fiducial, FiducialArray, FiducialTransform, FiducialTransformArray

__all__ = ['Fiducial', 'FiducialArray', 'FiducialTransform', 'FiducialTransformArray']
