<connections>
</connections>
