"""A small blocking WebSocket client for tests (RFC 6455), able to send malformed frames on purpose."""
import base64
import json
import os
import socket
import struct

OP_TEXT, OP_BINARY, OP_CLOSE, OP_PING, OP_PONG = 0x1, 0x2, 0x8, 0x9, 0xA


class HandshakeError(Exception):
    def __init__(self, status, response):
        super().__init__("handshake refused: %s" % status)
        self.status = status
        self.response = response


class WsClient:
    """Connects to ws://host:port/path; send_frame() writes any frame, recv_message() reads one."""

    def __init__(self, host, port, path="/ws", headers=None, timeout=5.0):
        self.sock = socket.create_connection((host, port), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        headers = dict(headers or {})
        headers.setdefault("Host", "%s:%d" % (host, port))
        lines = ["GET %s HTTP/1.1" % path, "Upgrade: websocket", "Connection: Upgrade",
                 "Sec-WebSocket-Key: " + key, "Sec-WebSocket-Version: 13"]
        for name, value in headers.items():
            lines.append("%s: %s" % (name, value))
        self.sock.sendall(("\r\n".join(lines) + "\r\n\r\n").encode())
        response = b""
        while b"\r\n\r\n" not in response:
            chunk = self.sock.recv(4096)
            if not chunk:
                break
            response += chunk
        head, _, self._buffer = response.partition(b"\r\n\r\n")
        status = head.split(b"\r\n", 1)[0].decode(errors="replace")
        if " 101 " not in status + " ":
            self.sock.close()
            raise HandshakeError(status, response)

    def send_frame(self, opcode, payload, fin=True, mask=True, rsv=0):
        header = bytes([(0x80 if fin else 0) | (rsv << 4) | opcode])
        length = len(payload)
        mask_bit = 0x80 if mask else 0
        if length < 126:
            header += bytes([mask_bit | length])
        elif length < 65536:
            header += bytes([mask_bit | 126]) + struct.pack("!H", length)
        else:
            header += bytes([mask_bit | 127]) + struct.pack("!Q", length)
        if mask:
            key = os.urandom(4)
            payload = bytes(b ^ key[i % 4] for i, b in enumerate(payload))
            header += key
        self.sock.sendall(header + payload)

    def send_text(self, text):
        self.send_frame(OP_TEXT, text.encode("utf-8") if isinstance(text, str) else text)

    def send_json(self, obj):
        self.send_text(json.dumps(obj))

    def _fill(self, count):
        # Reads until `count` bytes are buffered; a timeout leaves the buffer intact, so a frame
        # is never half consumed.
        while len(self._buffer) < count:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("closed by server")
            self._buffer += chunk

    def recv_frame(self):
        self._fill(2)
        length, offset = self._buffer[1] & 0x7F, 2
        if length == 126:
            self._fill(4)
            length, offset = struct.unpack("!H", self._buffer[2:4])[0], 4
        elif length == 127:
            self._fill(10)
            length, offset = struct.unpack("!Q", self._buffer[2:10])[0], 10
        self._fill(offset + length)
        opcode = self._buffer[0] & 0x0F
        payload = self._buffer[offset:offset + length]
        self._buffer = self._buffer[offset + length:]
        return opcode, payload

    def recv_message(self):
        """Returns the next text message as a dict, answering pings; raises ConnectionError on close."""
        while True:
            opcode, payload = self.recv_frame()
            if opcode == OP_PING:
                self.send_frame(OP_PONG, payload)
            elif opcode == OP_CLOSE:
                raise ConnectionError("close frame %r" % payload[:2])
            elif opcode == OP_TEXT:
                return json.loads(payload.decode("utf-8"))

    def recv_until(self, predicate, limit=200):
        for _ in range(limit):
            msg = self.recv_message()
            if predicate(msg):
                return msg
        raise AssertionError("no matching message in %d" % limit)

    def close(self):
        try:
            self.send_frame(OP_CLOSE, struct.pack("!H", 1000))
        except OSError:
            pass
        self.sock.close()
