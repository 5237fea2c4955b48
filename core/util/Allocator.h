#pragma once

namespace passage::core {

/// Keeps freed memory in the process for the next allocation instead of
/// handing it back to the system at once. Called once by a program's main()
/// (passage, passage-cli), never by the library: it sets the process's
/// allocator.
///
/// glibc gives every freed block above its mmap threshold back to the
/// kernel, and the next one of that size comes back as fresh pages that the
/// kernel zeroes one fault at a time. The bucket search's slot arrays are
/// about a megabyte a node, and the fuel–ETA curve runs a few hundred
/// searches, so the paper case's curve made some 600 000 page faults and took
/// 4.4–6.7 s, against 1.1 s with the freed blocks kept (18 000 faults, the
/// same 105–112 MB peak).
///
/// Blocks up to 64 MB are taken from the heap and a free heap top is kept
/// up to 256 MB. No effect on other C libraries.
void keepFreedMemoryForReuse();

} // namespace passage::core
