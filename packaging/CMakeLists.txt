# Packaging (CPack .deb) is configured here.
