from fiducial_msgs.msg import Fiducial, FiducialArray, FiducialTransform, FiducialTransformArray


def test_upstream_field_layout():
    assert FiducialTransformArray.__slots__ == ['header', 'image_seq', 'transforms']
    assert FiducialTransform.__slots__ == [
        'fiducial_id', 'transform', 'image_error', 'object_error', 'fiducial_area']
    assert Fiducial.__slots__ == [
        'fiducial_id', 'direction', 'x0', 'y0', 'x1', 'y1', 'x2', 'y2', 'x3', 'y3']
    assert FiducialArray.__slots__ == ['header', 'image_seq', 'fiducials']


def test_types_match_upstream_text():
    assert FiducialTransformArray._slot_types == [
        'std_msgs/Header', 'int32', 'leader_follower/FiducialTransform[]']
    msg = FiducialTransformArray()
    msg.transforms.append(FiducialTransform(fiducial_id=3))
    assert msg.transforms[0].transform.rotation.w == 0.0
