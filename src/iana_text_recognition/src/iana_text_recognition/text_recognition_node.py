"""ROS wrapper of the door-sign reader: zoom_camera/image_raw in, texts_in_image out.

The image callback only stores the newest frame; a worker thread reads it, so a slow OCR pass (about a
second on two cores) never queues frames or blocks the subscriber, and the node reads the freshest sign.
"""

import threading

import rospy
from cv_bridge import CvBridge, CvBridgeError
from sensor_msgs.msg import Image

from iana_msgs.msg import TextInImage, TextsInImage

from .ocr_engines import EngineUnavailable, make_engine
from .sign_reader import SignReader
from .text_recognition_config import reader_config_from_params

_SUPPORTED_ENCODINGS = ('bgr8', 'rgb8', 'mono8', 'bgra8', 'rgba8')


def build_engines(config, language, timeout_sec, threads):
    """Creates the configured engines; a missing one is replaced by the other (logged), never fatal."""
    engines = {}
    for name in {config.room_number_engine, config.name_line_engine} | ({'rapidocr'} if config.full_detection_fallback else set()):
        try:
            engines[name] = make_engine(name, language, timeout_sec, threads)
        except (EngineUnavailable, ValueError) as error:
            rospy.logerr('text_recognition: OCR engine %r unavailable: %s', name, error)
    if not engines:
        raise EngineUnavailable('no OCR engine could be started')
    for attribute in ('room_number_engine', 'name_line_engine'):
        if getattr(config, attribute) not in engines:
            substitute = sorted(engines)[0]
            rospy.logwarn('text_recognition: using %r for %s instead', substitute, attribute)
            setattr(config, attribute, substitute)
    if config.full_detection_fallback and 'rapidocr' not in engines:
        config.full_detection_fallback = False
    return engines


class TextRecognitionNode:
    def __init__(self):
        params = rospy.get_param('~', {})
        self.config = reader_config_from_params(params)
        engines = build_engines(self.config, params.get('language', 'deu'),
                                float(params.get('tesseract_timeout_sec', 5.0)), int(params.get('ocr_threads', 0)))
        self.reader = SignReader(self.config, engines)
        self.max_rate_hz = float(params.get('max_rate_hz', 1.0))
        self.bridge = CvBridge()
        self.lock = threading.Condition()
        self.latest = None  # guarded by lock
        self.publisher = rospy.Publisher('texts_in_image', TextsInImage, queue_size=5)
        self.subscriber = rospy.Subscriber('zoom_camera/image_raw', Image, self.on_image, queue_size=1,
                                           buff_size=2 ** 24)
        self.worker = threading.Thread(target=self.run, name='text_recognition_worker', daemon=True)
        self.worker.start()
        rospy.loginfo('text_recognition: engines room=%s names=%s, lexicon %d words, patterns %s',
                      self.config.room_number_engine, self.config.name_line_engine, len(self.reader.lexicon),
                      list(self.config.room_number_patterns))

    def on_image(self, message):
        with self.lock:
            self.latest = message
            self.lock.notify()

    def run(self):
        rate = rospy.Rate(self.max_rate_hz) if self.max_rate_hz > 0 else None
        while not rospy.is_shutdown():
            with self.lock:
                while self.latest is None and not rospy.is_shutdown():
                    self.lock.wait(0.5)
                message, self.latest = self.latest, None
            if message is None:
                continue
            self.process(message)
            if rate is not None:
                try:
                    rate.sleep()
                except rospy.ROSInterruptException:
                    return

    def process(self, message):
        if message.encoding not in _SUPPORTED_ENCODINGS:
            rospy.logerr_throttle(10, 'text_recognition: unsupported image encoding %r (want one of %s)'
                                  % (message.encoding, ', '.join(_SUPPORTED_ENCODINGS)))
            return
        try:
            image = self.bridge.imgmsg_to_cv2(message, desired_encoding='mono8' if message.encoding == 'mono8' else 'bgr8')
            result = self.reader.read(image)
        except (CvBridgeError, ValueError, TypeError) as error:
            rospy.logerr_throttle(10, 'text_recognition: bad image %dx%d %s: %s'
                                  % (message.width, message.height, message.encoding, error))
            return
        except Exception as error:  # an OCR engine bug must not end the node
            rospy.logerr_throttle(10, 'text_recognition: reading failed: %r' % error)
            return
        out = TextsInImage()
        out.header = message.header
        out.image_width, out.image_height = message.width, message.height
        for reading in result.readings:
            text = TextInImage()
            text.text = reading.text
            text.kind = reading.kind
            text.x_min, text.y_min = reading.box.x_min, reading.box.y_min
            text.x_max, text.y_max = reading.box.x_max, reading.box.y_max
            text.confidence = float(max(0.0, min(1.0, reading.confidence)))
            out.texts.append(text)
        self.publisher.publish(out)
        if result.readings:
            rospy.logdebug('text_recognition: %.2f s, %s', result.seconds, [r.text for r in result.readings])


def main():
    rospy.init_node('text_recognition')
    try:
        TextRecognitionNode()
    except EngineUnavailable as error:
        rospy.logfatal('text_recognition: %s', error)
        return
    rospy.spin()
