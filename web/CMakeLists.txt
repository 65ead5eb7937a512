# Placeholder replaced by the web app target.
