#!/usr/bin/env python3
# Writes the RTZP packages of this folder from ../rtz/samples/Rtzp/Basic/DefaultWaypoint.rtz
# (the RTZ sample set, LICENSE.AndyNibbs-RTZ.txt in ../rtz) and checks each with
# Python's zipfile, a reader independent of passage. Run from the repository root.
import struct, zlib, zipfile, sys, io
src = open('tests/data/routefiles/rtz/samples/Rtzp/Basic/DefaultWaypoint.rtz','rb').read()
out = 'tests/data/routefiles/rtzp/'
# Stored (method 0), with an archive comment: Python's zipfile writes it.
with zipfile.ZipFile(out + 'stored-with-comment.rtzp', 'w', zipfile.ZIP_STORED) as z:
    z.writestr('DefaultWaypoint.rtz', src)
    z.comment = b'written by Python zipfile, stored, for passage tests'
# ZIP64 by hand (APPNOTE 4.3.14-4.3.16, 4.5.3): the 32-bit sizes and offset
# all ones, the real ones in ZIP64 extra fields, a ZIP64 end record.
name = b'DefaultWaypoint.rtz'
comp = zlib.compressobj(9, zlib.DEFLATED, -15); data = comp.compress(src) + comp.flush()
crc = zlib.crc32(src) & 0xffffffff
local_extra = struct.pack('<HHQQ', 1, 16, len(src), len(data))
local = struct.pack('<IHHHHHIIIHH', 0x04034b50, 45, 0, 8, 0, 0x21, crc, 0xffffffff, 0xffffffff, len(name), len(local_extra)) + name + local_extra
central_extra = struct.pack('<HHQQQ', 1, 24, len(src), len(data), 0)
central = struct.pack('<IHHHHHHIIIHHHHHII', 0x02014b50, 45, 45, 0, 8, 0, 0x21, crc, 0xffffffff, 0xffffffff, len(name), len(central_extra), 0, 0, 0, 0, 0xffffffff) + name + central_extra
body = local + data
cd_offset = len(body)
z64_offset = cd_offset + len(central)
z64 = struct.pack('<IQHHIIQQQQ', 0x06064b50, 44, 45, 45, 0, 0, 1, 1, len(central), cd_offset)
locator = struct.pack('<IIQI', 0x07064b50, 0, z64_offset, 1)
end = struct.pack('<IHHHHIIH', 0x06054b50, 0, 0, 0xffff, 0xffff, 0xffffffff, 0xffffffff, 0)
open(out + 'zip64.rtzp', 'wb').write(body + central + z64 + locator + end)
# Check both with an independent reader.
for f in ('stored-with-comment.rtzp', 'zip64.rtzp'):
    with zipfile.ZipFile(out + f) as z:
        assert z.read('DefaultWaypoint.rtz') == src, f
        print(f, [(i.filename, i.compress_type, i.file_size) for i in z.infolist()])
