package org.robustroute.graph.osm;

import com.google.protobuf.ByteString;
import com.google.protobuf.CodedInputStream;
import com.google.protobuf.WireFormat;
import java.io.IOException;

/**
 * Tells whether a decompressed PBF {@code PrimitiveBlock} holds dense nodes alone, and how many, by walking its
 * protobuf fields without decoding them: the ways pass of an import needs only this of such a block.
 */
final class DenseOnly {
    /** PrimitiveBlock.primitivegroup */
    private static final int PRIMITIVE_GROUP = 2;
    /** PrimitiveGroup.dense */
    private static final int DENSE = 2;
    /** DenseNodes.id (packed sint64) */
    private static final int DENSE_ID = 1;

    private DenseOnly() {
    }

    /** @return the protobuf tag of a field number and wire type */
    private static int tag(int field, int wireType) {
        return field << 3 | wireType;
    }

    /**
     * @param block the bytes of a PrimitiveBlock
     * @return the number of dense nodes when every group of the block is a dense node group; -1 when a group holds
     *     anything else (plain nodes, ways, relations, change sets) or the bytes are no well-formed message (the
     *     block is then decoded in full, which refuses it)
     */
    static long nodes(ByteString block) {
        try {
            CodedInputStream in = block.newCodedInput();
            long nodes = 0;
            for (int tag = in.readTag(); tag != 0; tag = in.readTag()) {
                if (tag == tag(PRIMITIVE_GROUP, WireFormat.WIRETYPE_LENGTH_DELIMITED)) {
                    int outer = in.pushLimit(in.readRawVarint32());
                    long n = groupNodes(in);
                    if (n < 0) {
                        return -1;
                    }
                    in.popLimit(outer);
                    nodes += n;
                } else if (!in.skipField(tag)) {
                    return -1;
                }
            }
            return nodes;
        } catch (IOException e) {
            return -1;
        }
    }

    /** @return the dense nodes of the group the stream is limited to, -1 when it holds anything else */
    private static long groupNodes(CodedInputStream in) throws IOException {
        long nodes = 0;
        for (int tag = in.readTag(); tag != 0; tag = in.readTag()) {
            if (tag != tag(DENSE, WireFormat.WIRETYPE_LENGTH_DELIMITED)) {
                return -1;
            }
            int group = in.pushLimit(in.readRawVarint32());
            nodes += denseIds(in);
            in.popLimit(group);
        }
        return nodes;
    }

    /** @return the number of ids of the DenseNodes message the stream is limited to */
    private static long denseIds(CodedInputStream in) throws IOException {
        long ids = 0;
        for (int tag = in.readTag(); tag != 0; tag = in.readTag()) {
            if (tag == tag(DENSE_ID, WireFormat.WIRETYPE_LENGTH_DELIMITED)) {
                int dense = in.pushLimit(in.readRawVarint32());
                while (!in.isAtEnd()) {
                    in.readRawVarint64();
                    ids++;
                }
                in.popLimit(dense);
            } else if (tag == tag(DENSE_ID, WireFormat.WIRETYPE_VARINT)) {
                in.readRawVarint64();
                ids++;
            } else if (!in.skipField(tag)) {
                throw new IOException("end group in DenseNodes");
            }
        }
        return ids;
    }
}
