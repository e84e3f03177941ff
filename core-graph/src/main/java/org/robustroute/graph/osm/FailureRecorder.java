package org.robustroute.graph.osm;

import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;

/** Remembers the first read failure of the decompressed stream, which the XML parser hides. */
final class FailureRecorder extends FilterInputStream {
    IOException failure;

    FailureRecorder(InputStream in) {
        super(in);
    }

    @Override
    public int read() throws IOException {
        try {
            return super.read();
        } catch (IOException e) {
            failure = failure == null ? e : failure;
            throw e;
        }
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        try {
            return super.read(b, off, len);
        } catch (IOException e) {
            failure = failure == null ? e : failure;
            throw e;
        }
    }
}
