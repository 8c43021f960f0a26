"""An emulator of the MBot Classic's Pico firmware on a pseudo-terminal.

An independent implementation of the serial protocol (struct.pack/unpack; it shares no code
with the C++ codec) so the bridge is tested against a second reading of the specification.
"""
from .emulator import FirmwareEmulator, encode_frame, FrameParser, TOPICS, checksum  # noqa: F401
