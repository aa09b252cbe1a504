# Writes the resources of LoaderTest into the folder given (tests/java/resources/m3gtest/res):
#   python3 make_res.py res
# Everything is made here (a 4x4 RGB PNG and hand-made .m3g files); no third-party data.
import struct, zlib, os, sys
out = sys.argv[1]
def u8(x): return struct.pack('<B', x)
def u32(x): return struct.pack('<I', x)
def s(x): return x.encode() + b'\0'
def obj(t, d): return u8(t) + u32(len(d)) + d
def section(objs):
    b = u8(0) + u32(len(objs) + 13) + u32(len(objs)) + objs
    return b + u32(zlib.adler32(b) & 0xffffffff)
IDENT = bytes([0xAB,0x4A,0x53,0x52,0x31,0x38,0x34,0xBB,0x0D,0x0A,0x1A,0x0A])
def header(total, ext): return obj(0, u8(1)+u8(0)+u8(ext)+u32(total)+u32(0)+s("m3g tests"))
def m3g(ext_objs, objs):
    body = (section(ext_objs) if ext_objs else b'') + (section(objs) if objs else b'')
    hs = len(section(header(0, 1 if ext_objs else 0)))
    total = 12 + hs + len(body)
    return IDENT + section(header(total, 1 if ext_objs else 0)) + body
def ext(uri): return obj(255, s(uri))
def obj3d(uid=0): return u32(uid) + u32(0) + u32(0)
def texture(img, uid): return obj(17, obj3d(uid) + u8(0)+u8(0) + u32(img) + bytes(3) + u8(227) + u8(241)+u8(241)+u8(208)+u8(210))
def appearance(uid, textures): return obj(3, obj3d(uid) + u8(0) + u32(0)*4 + u32(len(textures)) + b''.join(u32(t) for t in textures))
def png(w, h):
    def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
    raw = b''.join(b'\0' + b''.join(bytes((x * 60, y * 60, 200)) for x in range(w)) for y in range(h))
    return b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b'')
files = {
  'tex.png': png(4, 4),
  # 2 tex.png, 3 sub/inner.m3g (its Texture2D), 4 an Appearance with that texture
  'scene.m3g': m3g(ext('tex.png') + ext('sub/inner.m3g'), appearance(1, [3])),
  # 2 ../tex.png (the same resource as the scene's tex.png), 3 a Texture2D of it
  'sub/inner.m3g': m3g(ext('../tex.png'), texture(2, 2)),
  'missing.m3g': m3g(ext('nothere.png'), b''),
  'escape.m3g': m3g(ext('../LoaderTest.class'), b''),
}
for n, b in files.items():
    open(os.path.join(out, n), 'wb').write(b)
