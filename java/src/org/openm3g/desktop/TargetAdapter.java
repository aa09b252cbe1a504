package org.openm3g.desktop;

import java.awt.image.BufferedImage;
import java.awt.image.DataBuffer;
import java.awt.image.DataBufferInt;
import java.awt.image.SampleModel;
import java.awt.image.SinglePixelPackedSampleModel;
import java.awt.image.WritableRaster;
import java.util.Hashtable;

/**
 * Lets Graphics3D.bindTarget draw into a java.awt.image.BufferedImage.
 *
 * javax.microedition.m3g finds this class by name and, as it may only name
 * CLDC 1.1 classes, sees it as a read-only Hashtable: {@link #get(Object)}
 * maps an image to its pixels as
 * {int[] argb, Integer offset, Integer stride, Integer width, Integer height,
 * Boolean hasAlpha}, pixel (x, y) at argb[offset + y * stride + x], row 0 at
 * the top (hasAlpha false: the top byte is not alpha, read it as opaque);
 * null for anything it cannot render into.
 *
 * Accepted: TYPE_INT_ARGB and TYPE_INT_RGB images (sub-images too), whose
 * DataBufferInt holds exactly 0xAARRGGBB (0x00RRGGBB) values; the array is
 * the image's own, so what is written into it is the image (no copy-back).
 * Refused: every other type, TYPE_INT_ARGB_PRE included (premultiplied
 * alpha), and TYPE_INT_BGR (other channel order).
 */
public final class TargetAdapter extends Hashtable<Object, Object> {

    private static final long serialVersionUID = 1L;

    public TargetAdapter() {
    }

    @Override
    public Object get(Object target) {
        if (!(target instanceof BufferedImage)) {
            return null;
        }
        BufferedImage img = (BufferedImage) target;
        int type = img.getType();
        if (type != BufferedImage.TYPE_INT_ARGB && type != BufferedImage.TYPE_INT_RGB) {
            return null;
        }
        WritableRaster r = img.getRaster();
        DataBuffer db = r.getDataBuffer();
        SampleModel sm = r.getSampleModel();
        if (!(db instanceof DataBufferInt) || db.getNumBanks() != 1
            || !(sm instanceof SinglePixelPackedSampleModel)) {
            return null;
        }
        SinglePixelPackedSampleModel packed = (SinglePixelPackedSampleModel) sm;
        int stride = packed.getScanlineStride();
        int offset = db.getOffset()
                     + packed.getOffset(r.getMinX() - r.getSampleModelTranslateX(),
                                        r.getMinY() - r.getSampleModelTranslateY());
        return new Object[] {((DataBufferInt) db).getData(), Integer.valueOf(offset),
                             Integer.valueOf(stride), Integer.valueOf(img.getWidth()),
                             Integer.valueOf(img.getHeight()),
                             Boolean.valueOf(type == BufferedImage.TYPE_INT_ARGB)};
    }

    @Override
    public boolean containsKey(Object target) {
        return get(target) != null;
    }

    @Override
    public synchronized Object put(Object key, Object value) {
        throw new UnsupportedOperationException("TargetAdapter is read-only");
    }
}
