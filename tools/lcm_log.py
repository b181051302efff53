"""Reading lcm-logger files in Python (the event layout of LCM's eventlog.c): for the fuzz
corpus and the fault matrix, which need the raw bytes of each message."""
import struct

SYNC = 0xEDA1DA01


def events(path, start=0):
    """(offset after, channel, data) of every complete event from byte `start` of an LCM log;
    stops at the first incomplete one (a file still being written) or a bad sync word."""
    with open(path, "rb") as f:
        f.seek(start)
        while True:
            head = f.read(28)
            if len(head) < 28:
                return
            sync, _, _, clen, dlen = struct.unpack(">IqqII", head)
            if sync != SYNC:
                return
            channel = f.read(clen)
            data = f.read(dlen)
            if len(channel) < clen or len(data) < dlen:
                return
            yield f.tell(), channel.decode("utf-8", "replace"), data


if __name__ == "__main__":  # a module; run as a script it says what it is
    print(__doc__.strip())
